package org.pddls.reasoning.owl;

/**
 * What OWL's open-world semantics says of one ground fact: true in every model ({@link #ENTAILED}), false in
 * every model ({@link #CONTRADICTED}: its negation is entailed), or true in some and false in others
 * ({@link #NOT_ENTAILED}). Not entailed is not false: nothing is false just because it is not stated.
 */
public enum Entailment {
  ENTAILED,
  NOT_ENTAILED,
  CONTRADICTED
}
