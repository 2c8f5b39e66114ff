package org.pddls.core.diag;

/** How bad a diagnostic is. A warning never stops processing; an error stops it at the end of the pass; a fatal at once. */
public enum Severity {
  WARNING("warning"),
  ERROR("error"),
  FATAL("fatal error");

  private final String label;

  Severity(String label) {
    this.label = label;
  }

  /** The word gcc prints: {@code warning}, {@code error}, {@code fatal error}. */
  public String label() {
    return label;
  }
}
