// Tokens of PDDL 3.1 (Kovacs' BNF) and of the PDDLS (:context ...) extension.
//
// Keywords are case-insensitive, as PDDL says; token text keeps the original spelling. Word keywords are
// tokens of their own so that the grammar can dispatch on them, and the parser's `name` rule accepts them
// again wherever PDDL allows a name (logistics' predicate `at`, an object named `start`, ...).
//
// The lexer never fails: characters that start no token become ERROR_CHAR, unterminated strings and IRIs
// become UNTERMINATED_* tokens. All of them go to the ERRORS channel, where the pre-scan reports them with a
// readable message and the parser does not see them.
lexer grammar PddlsLexer;

options { caseInsensitive = true; }

channels { ERRORS }

LP: '(';
RP: ')';

// Sections and their parts: one token each. Any other `:word` is a KEYWORD (a requirement flag).
K_DOMAIN: ':domain';
K_REQUIREMENTS: ':requirements';
K_TYPES: ':types';
K_CONSTANTS: ':constants';
K_PREDICATES: ':predicates';
K_FUNCTIONS: ':functions';
K_CONSTRAINTS: ':constraints';
K_ACTION: ':action';
K_DURATIVE_ACTION: ':durative-action';
K_DERIVED: ':derived';
K_PARAMETERS: ':parameters';
K_PRECONDITION: ':precondition';
K_EFFECT: ':effect';
K_DURATION: ':duration';
K_CONDITION: ':condition';
K_OBJECTS: ':objects';
K_INIT: ':init';
K_GOAL: ':goal';
K_METRIC: ':metric';
K_LENGTH: ':length';
K_SERIAL: ':serial';
K_PARALLEL: ':parallel';
K_CONTEXT: ':context';
KEYWORD: ':' [a-z] NAME_CHAR*;

// Word keywords. Keep this list in sync with the parser's `name` rule.
DEFINE: 'define';
DOMAIN: 'domain';
PROBLEM: 'problem';
EITHER: 'either';
AND: 'and';
OR: 'or';
NOT: 'not';
IMPLY: 'imply';
EXISTS: 'exists';
FORALL: 'forall';
WHEN: 'when';
PREFERENCE: 'preference';
AT: 'at';
OVER: 'over';
START: 'start';
END: 'end';
ALL: 'all';
ALWAYS: 'always';
SOMETIME: 'sometime';
WITHIN: 'within';
AT_MOST_ONCE: 'at-most-once';
SOMETIME_AFTER: 'sometime-after';
SOMETIME_BEFORE: 'sometime-before';
ALWAYS_WITHIN: 'always-within';
HOLD_DURING: 'hold-during';
HOLD_AFTER: 'hold-after';
ASSIGN: 'assign';
INCREASE: 'increase';
DECREASE: 'decrease';
SCALE_UP: 'scale-up';
SCALE_DOWN: 'scale-down';
MINIMIZE: 'minimize';
MAXIMIZE: 'maximize';
TOTAL_TIME: 'total-time';
IS_VIOLATED: 'is-violated';
UNDEFINED: 'undefined';

DURATION_VAR: '?duration';
CONTINUOUS_TIME: '#t';

EQ: '=';
LE: '<=';
GE: '>=';
LT: '<';
GT: '>';
PLUS: '+';
MINUS: '-';
STAR: '*';
SLASH: '/';

// A number as written; a leading '-' without space belongs to it, as in (= (f) -1).
NUMBER: '-'? DIGIT+ ('.' DIGIT*)? | '-'? '.' DIGIT+;

VARIABLE: '?' [\p{L}0-9_] NAME_CHAR*;

// PDDL names are [a-z_][a-z0-9_-]*; published benchmarks also use '.' and names that start with a digit
// (a name made of digits only is a NUMBER, which is listed first). Letters beyond ASCII are accepted too.
NAME: [\p{L}_] NAME_CHAR* | DIGIT NAME_CHAR*;

// IRIs of the (:context ...) section. A bare IRI is a word with a ':' in it: absolute with any scheme
// (uri:cril/action/clear, http://..., urn:x:y) or compact (k:Item); the JSON-LD processor tells them apart.
IRI: [\p{L}] (NAME_CHAR | '+')* ':' IRI_CHAR*;
ANGLE_IRI: '<' ANGLE_CHAR+ '>';
QUOTED: '"' (~["\\\r\n] | '\\' ~[\r\n])* '"';
JSONLD_KEYWORD: '@' [a-z] [a-z0-9_-]*;

COMMENT: ';' ~[\r\n]* -> skip;
WS: [ \t\r\n\f\u000B]+ -> skip;

// Lexical errors, reported by the pre-scan. An unterminated <...> needs a letter after '<' so that
// (< a b) and (<= a b) stay comparisons.
UNTERMINATED_ANGLE_IRI: '<' [a-z] ANGLE_CHAR* -> channel(ERRORS);
UNTERMINATED_QUOTED: '"' (~["\\\r\n] | '\\' ~[\r\n])* '\\'? -> channel(ERRORS);
ERROR_CHAR: . -> channel(ERRORS);

fragment DIGIT: [0-9];
fragment NAME_CHAR: [\p{L}\p{N}_.\-];
fragment IRI_CHAR: ~[ \t\r\n\f\u000B();"<>];
fragment ANGLE_CHAR: ~[ \t\r\n\f\u000B"<>];
