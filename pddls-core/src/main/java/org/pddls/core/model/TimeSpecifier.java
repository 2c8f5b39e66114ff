package org.pddls.core.model;

/** When a condition or effect of a durative action holds or happens. */
public enum TimeSpecifier {
  AT_START("at start"),
  AT_END("at end"),
  OVER_ALL("over all");

  private final String keyword;

  TimeSpecifier(String keyword) {
    this.keyword = keyword;
  }

  public String keyword() {
    return keyword;
  }
}
