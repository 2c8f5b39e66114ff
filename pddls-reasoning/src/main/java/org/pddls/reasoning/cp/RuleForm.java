package org.pddls.reasoning.cp;

/** How a rule is written; the query or shape form it turns out to have is decided when it is evaluated. */
public enum RuleForm {
  /** A SPARQL query literal: SELECT (one variable per argument), ASK (0-ary) or CONSTRUCT (binary). */
  SPARQL,
  /** A SHACL shape IRI: a shape with SHACL-AF rules, or a pair shape that argument tuples must conform to. */
  SHACL_SHAPE
}
