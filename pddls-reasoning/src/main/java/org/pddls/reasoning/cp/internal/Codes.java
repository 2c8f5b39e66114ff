package org.pddls.reasoning.cp.internal;

/** The stable diagnostic codes of conditional predicates (greppable in messages and documented in the README). */
final class Codes {
  static final String MISSING_SHAPE = "cp-missing-shape";
  static final String NOT_A_RULE = "cp-not-a-rule";
  static final String SPARQL_SYNTAX = "cp-sparql-syntax";
  static final String UPDATE_REFUSED = "cp-update-refused";
  static final String FORM_REFUSED = "cp-form-refused";
  static final String SERVICE_REFUSED = "cp-service-refused";
  static final String SCRIPT_REFUSED = "cp-script-refused";
  static final String JAVA_REFUSED = "cp-java-refused";
  static final String ARITY = "cp-arity";
  static final String TIMEOUT = "cp-timeout";
  static final String RESULT_CAP = "cp-result-cap";
  static final String NON_IRI_ARGUMENT = "cp-non-iri-argument";
  static final String NO_CANDIDATES = "cp-pair-no-candidates";
  static final String SHACL_FAILED = "cp-shacl-failed";
  static final String FOREIGN_TRIPLES = "cp-foreign-triples";

  private Codes() {}
}
