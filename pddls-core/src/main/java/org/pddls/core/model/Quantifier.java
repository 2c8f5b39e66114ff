package org.pddls.core.model;

/** The two quantifiers of PDDL goal descriptions and effects. */
public enum Quantifier {
  EXISTS("exists"),
  FORALL("forall");

  private final String keyword;

  Quantifier(String keyword) {
    this.keyword = keyword;
  }

  public String keyword() {
    return keyword;
  }
}
