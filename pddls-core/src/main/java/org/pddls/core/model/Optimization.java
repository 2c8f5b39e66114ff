package org.pddls.core.model;

/** The direction of a {@code :metric}. */
public enum Optimization {
  MINIMIZE("minimize"),
  MAXIMIZE("maximize");

  private final String keyword;

  Optimization(String keyword) {
    this.keyword = keyword;
  }

  public String keyword() {
    return keyword;
  }
}
