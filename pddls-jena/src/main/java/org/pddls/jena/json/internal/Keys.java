package org.pddls.jena.json.internal;

/**
 * The keys and kind names of PDDL-JSON. Each is a term of the vocabulary context
 * ({@code ontologies/pddl-context.jsonld}) so that the same document is JSON-LD once that context is added;
 * a test checks that every one is defined there.
 */
public final class Keys {
  private Keys() {}

  public static final String TYPE = "@type";
  public static final String CONTEXT = "@context";
  public static final String VALUE = "@value";

  // documents
  public static final String DOMAIN = "pddl:domain";
  public static final String PROBLEM = "pddl:problem";
  public static final String REQUIREMENTS = "pddl:requirements";
  public static final String TYPES = "pddl:types";
  public static final String CONSTANTS = "pddl:constants";
  public static final String PREDICATES = "pddl:predicates";
  public static final String FUNCTIONS = "pddl:functions";
  public static final String CONSTRAINTS = "pddl:constraints";
  public static final String STRUCTURE = "pddl:structure";
  public static final String OBJECTS = "pddl:objects";
  public static final String INIT = "pddl:init";
  public static final String GOAL = "pddl:goal";
  public static final String METRIC = "pddl:metric";
  public static final String LENGTH = "pddl:length";

  // declarations
  public static final String TYPE_NAME = "pddl:typeName";
  public static final String SUPERTYPE = "pddl:supertype";
  public static final String OF_TYPE = "pddl:type";
  public static final String EITHER = "pddl:either";
  public static final String OBJECT = "pddl:object";
  public static final String VARIABLE = "pddl:variable";
  public static final String PREDICATE = "pddl:predicate";
  public static final String FUNCTION = "pddl:function";
  public static final String ACTION = "pddl:action";
  public static final String PARAMETERS = "pddl:parameters";
  public static final String VARIABLES = "pddl:variables";

  // structures, formulas, effects, expressions
  public static final String PRECONDITION = "pddl:precondition";
  public static final String EFFECT = "pddl:effect";
  public static final String DURATION = "pddl:duration";
  public static final String CONDITION = "pddl:condition";
  public static final String BODY = "pddl:body";
  public static final String OPERANDS = "pddl:operands";
  public static final String OPERAND = "pddl:operand";
  public static final String ANTECEDENT = "pddl:antecedent";
  public static final String CONSEQUENT = "pddl:consequent";
  public static final String OPERATOR = "pddl:operator";
  public static final String LEFT = "pddl:left";
  public static final String RIGHT = "pddl:right";
  public static final String PREFERENCE = "pddl:preference";
  public static final String WHEN = "pddl:when";
  public static final String NUMBERS = "pddl:numbers";
  public static final String ATOM = "pddl:atom";
  public static final String EFFECTS = "pddl:effects";
  public static final String TARGET = "pddl:target";
  public static final String FLUENT_VALUE = "pddl:value";
  public static final String ARGUMENTS = "pddl:arguments";
  public static final String TIME = "pddl:time";
  public static final String LITERAL = "pddl:literal";
  public static final String OPTIMIZATION = "pddl:optimization";
  public static final String EXPRESSION = "pddl:expression";
  public static final String SERIAL = "pddl:serial";
  public static final String PARALLEL = "pddl:parallel";
  public static final String NAME = "pddl:name";

  // the PDDLS context as data, and the symbol tables of PDDL-JSON-LD
  public static final String PDDLS_CONTEXT = "pddls:context";
  public static final String TERM = "pddls:term";
  public static final String IRI = "pddls:iri";
  public static final String FORM = "pddls:form";
  public static final String DOCUMENT = "pddls:document";
  public static final String INSTANCE_SYMBOLS = "pddls:instanceSymbols";
  public static final String VOCABULARY_SYMBOLS = "pddls:vocabularySymbols";

  /** Kinds: values of {@code @type}. */
  public static final class Kind {
    private Kind() {}

    public static final String DOMAIN = "pddl:Domain";
    public static final String PROBLEM = "pddl:Problem";
    public static final String TYPE = "pddl:Type";
    public static final String CONSTANT = "pddl:Constant";
    public static final String OBJECT = "pddl:Object";
    public static final String PREDICATE = "pddl:Predicate";
    public static final String FUNCTION = "pddl:Function";
    public static final String PARAMETER = "pddl:Parameter";
    public static final String VARIABLE = "pddl:Variable";
    public static final String ACTION = "pddl:Action";
    public static final String DURATIVE_ACTION = "pddl:DurativeAction";
    public static final String DERIVED_PREDICATE = "pddl:DerivedPredicate";
    public static final String ATOM = "pddl:Atom";
    public static final String NOT = "pddl:Not";
    public static final String AND = "pddl:And";
    public static final String OR = "pddl:Or";
    public static final String IMPLY = "pddl:Imply";
    public static final String EXISTS = "pddl:Exists";
    public static final String FORALL = "pddl:Forall";
    public static final String COMPARISON = "pddl:Comparison";
    public static final String PREFERENCE = "pddl:Preference";
    public static final String TIMED = "pddl:Timed";
    public static final String MODAL = "pddl:Modal";
    public static final String DELETE = "pddl:Delete";
    public static final String AND_EFFECT = "pddl:AndEffect";
    public static final String FORALL_EFFECT = "pddl:ForallEffect";
    public static final String WHEN = "pddl:When";
    public static final String FLUENT_UPDATE = "pddl:FluentUpdate";
    public static final String TIMED_EFFECT = "pddl:TimedEffect";
    public static final String FUNCTION_TERM = "pddl:FunctionTerm";
    public static final String ARITHMETIC = "pddl:Arithmetic";
    public static final String IS_VIOLATED = "pddl:IsViolated";
    public static final String EITHER = "pddl:Either";
    public static final String FLUENT_ASSIGNMENT = "pddl:FluentAssignment";
    public static final String TIMED_LITERAL = "pddl:TimedLiteral";
    public static final String METRIC = "pddl:Metric";
    public static final String LENGTH = "pddl:Length";
    public static final String TERM_MAPPING = "pddls:TermMapping";
    public static final String CONTEXT_REFERENCE = "pddls:ContextReference";
    public static final String DECIMAL = "xsd:decimal";
  }
}
