// PDDL 3.1 (Kovacs' BNF) domains and problems, with the PDDLS (:context ...) section.
//
// Deliberately more permissive than the BNF where that keeps the grammar LL(1)/LL(2)-friendly and the error
// messages ours rather than ANTLR's:
// - sections are a flat list; their order and uniqueness are checked by the model builder (section-order,
//   duplicate-section), which warns or fails as ParserSettings.strict says;
// - the parts of an action (:parameters, :precondition, :effect, ...) are a flat list checked the same way;
// - typed lists are flat sequences of names and `- type`, grouped by the model builder;
// - one goal-description rule serves preconditions, goals, durative conditions, duration constraints and
//   trajectory constraints; which construct may appear where is the checker's business;
// - one expression rule serves numeric expressions and the operands of comparisons; `total-time`,
//   `(total-time)`, `(is-violated p)` and `undefined` are recognised by the model builder.
parser grammar PddlsGrammar;

options { tokenVocab = PddlsLexer; }

document: (domain | problem) EOF;

// ---------------------------------------------------------------- domains

domain: LP DEFINE LP DOMAIN name RP domainSection* RP;

domainSection
  : requirementsDef
  | typesDef
  | constantsDef
  | predicatesDef
  | functionsDef
  | constraintsDef
  | contextDef
  | actionDef
  | durativeActionDef
  | derivedDef
  ;

requirementsDef: LP K_REQUIREMENTS requirement* RP;

// A requirement flag as written; `:constraints` is also a section keyword.
requirement
  : KEYWORD | K_CONSTRAINTS | K_DOMAIN | K_TYPES | K_CONSTANTS | K_PREDICATES | K_FUNCTIONS | K_ACTION
  | K_DURATIVE_ACTION | K_DERIVED | K_PARAMETERS | K_PRECONDITION | K_EFFECT | K_DURATION | K_CONDITION
  | K_OBJECTS | K_INIT | K_GOAL | K_METRIC | K_LENGTH | K_SERIAL | K_PARALLEL | K_CONTEXT
  ;

typesDef: LP K_TYPES typedNames RP;

constantsDef: LP K_CONSTANTS typedNames RP;

predicatesDef: LP K_PREDICATES predicateSkeleton* RP;

predicateSkeleton: LP name typedVariables RP;

functionsDef: LP K_FUNCTIONS functionEntry* RP;

// `(f ?x - t) (g) - number (h) - location`: a type applies to the skeletons before it.
functionEntry: functionSkeleton | MINUS type;

functionSkeleton: LP name typedVariables RP;

constraintsDef: LP K_CONSTRAINTS goalOrEmpty RP;

actionDef: LP K_ACTION name actionPart* RP;

actionPart
  : K_PARAMETERS LP typedVariables RP   # parametersPart
  | K_PRECONDITION goalOrEmpty          # preconditionPart
  | K_EFFECT effectOrEmpty              # effectPart
  ;

durativeActionDef: LP K_DURATIVE_ACTION name durativePart* RP;

durativePart
  : K_PARAMETERS LP typedVariables RP   # durativeParametersPart
  | K_DURATION goalOrEmpty              # durationPart
  | K_CONDITION goalOrEmpty             # conditionPart
  | K_EFFECT effectOrEmpty              # durativeEffectPart
  ;

derivedDef: LP K_DERIVED predicateSkeleton goal RP;

// ---------------------------------------------------------------- problems

problem: LP DEFINE LP PROBLEM name RP problemSection* RP;

problemSection
  : domainRef
  | requirementsDef
  | objectsDef
  | initDef
  | goalDef
  | constraintsDef
  | metricDef
  | lengthDef
  | contextDef
  ;

domainRef: LP K_DOMAIN name RP;

objectsDef: LP K_OBJECTS typedNames RP;

initDef: LP K_INIT initElement* RP;

// Ground atoms take names only: that keeps a million-atom :init LL(2).
initElement
  : LP NOT initAtom RP                  # initNegated
  | LP EQ functionHead expression RP    # initAssignment
  | LP AT NUMBER initElement RP         # initTimed
  | initAtom                            # initPositive
  ;

initAtom: LP headName name* RP;

goalDef: LP K_GOAL goalOrEmpty RP;

metricDef: LP K_METRIC optimization expression RP;

optimization: MINIMIZE | MAXIMIZE;

lengthDef: LP K_LENGTH lengthBound* RP;

lengthBound: LP (K_SERIAL | K_PARALLEL) NUMBER RP;

// ---------------------------------------------------------------- the PDDLS context

contextDef: LP K_CONTEXT contextEntry* RP;

contextEntry
  : contextTerm MINUS iri   # termMapping
  | iri                     # contextReference
  ;

contextTerm: name | JSONLD_KEYWORD | IRI;

iri: IRI | ANGLE_IRI | QUOTED | name;

// ---------------------------------------------------------------- typed lists

// `a b - t c - (either u v) d`: names and types in the order written, grouped by the model builder.
typedNames: (name | MINUS type)*;

typedVariables: (VARIABLE | MINUS type)*;

type: name | LP EITHER name+ RP;

// ---------------------------------------------------------------- goal descriptions

goalOrEmpty: LP RP | goal;

goal
  : LP AND goal* RP                                   # andGoal
  | LP OR goal* RP                                    # orGoal
  | LP NOT goal RP                                    # notGoal
  | LP IMPLY goal goal RP                             # implyGoal
  | LP (EXISTS | FORALL) LP typedVariables RP goal RP # quantifiedGoal
  | LP PREFERENCE name? goal RP                       # preferenceGoal
  | LP timeSpecifier goal RP                          # timedGoal
  | LP (ALWAYS | SOMETIME | AT_MOST_ONCE) goal RP     # unaryModalGoal
  | LP (SOMETIME_AFTER | SOMETIME_BEFORE) goal goal RP # binaryModalGoal
  | LP (WITHIN | HOLD_AFTER) NUMBER goal RP           # boundedModalGoal
  | LP ALWAYS_WITHIN NUMBER goal goal RP              # alwaysWithinGoal
  | LP HOLD_DURING NUMBER NUMBER goal RP              # holdDuringGoal
  | LP comparisonOperator expression expression RP    # comparisonGoal
  | LP headName term* RP                              # atomGoal
  ;

timeSpecifier: AT START | AT END | OVER ALL;

comparisonOperator: EQ | LT | GT | LE | GE;

// ---------------------------------------------------------------- terms and expressions

term
  : name                    # nameTerm
  | VARIABLE                # variableTerm
  | LP headName term* RP    # functionTerm
  ;

expression
  : NUMBER                                            # numberExpression
  | (DURATION_VAR | CONTINUOUS_TIME)                  # specialExpression
  | VARIABLE                                          # variableExpression
  | name                                              # nameExpression
  | LP (PLUS | MINUS | STAR | SLASH) expression+ RP   # arithmeticExpression
  | LP headName term* RP                              # functionExpression
  ;

functionHead: LP headName term* RP | name;

// ---------------------------------------------------------------- effects

effectOrEmpty: LP RP | effect;

effect
  : LP AND effect* RP                                  # andEffect
  | LP FORALL LP typedVariables RP effect RP           # forallEffect
  | LP WHEN goal effect RP                             # whenEffect
  | LP NOT atom RP                                     # deleteEffect
  | LP AT (START | END) effect RP                      # timedEffect
  | LP updateOperator functionHead expression RP       # updateEffect
  | atom                                               # addEffect
  ;

updateOperator: ASSIGN | INCREASE | DECREASE | SCALE_UP | SCALE_DOWN;

atom: LP headName term* RP;

// ---------------------------------------------------------------- names

// Any name, keywords included: PDDL keywords are reserved only where they start a construct. Both rules are
// flat token sets (no rule calling another) because a big :init is mostly names.
name
  : NAME | DEFINE | DOMAIN | PROBLEM | EITHER | PREFERENCE | AT | OVER | START | END | ALL | ALWAYS
  | SOMETIME | WITHIN | AT_MOST_ONCE | SOMETIME_AFTER | SOMETIME_BEFORE | ALWAYS_WITHIN | HOLD_DURING
  | HOLD_AFTER | MINIMIZE | MAXIMIZE | TOTAL_TIME | IS_VIOLATED | UNDEFINED
  | AND | OR | NOT | IMPLY | EXISTS | FORALL | WHEN | ASSIGN | INCREASE | DECREASE | SCALE_UP | SCALE_DOWN
  ;

// The predicate or function of an atom: a name but for the words that start another construct there.
headName
  : NAME | DEFINE | DOMAIN | PROBLEM | EITHER | PREFERENCE | AT | OVER | START | END | ALL | ALWAYS
  | SOMETIME | WITHIN | AT_MOST_ONCE | SOMETIME_AFTER | SOMETIME_BEFORE | ALWAYS_WITHIN | HOLD_DURING
  | HOLD_AFTER | MINIMIZE | MAXIMIZE | TOTAL_TIME | IS_VIOLATED | UNDEFINED
  ;
