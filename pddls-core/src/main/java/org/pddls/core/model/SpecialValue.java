package org.pddls.core.model;

/** The built-in numeric symbols of PDDL 2.1-3.1, and {@code undefined} for object-fluent assignments. */
public record SpecialValue(Kind kind, SourceSpan span) implements NumericExpression {

  public enum Kind {
    TOTAL_TIME("total-time"),
    DURATION("?duration"),
    CONTINUOUS_TIME("#t"),
    UNDEFINED("undefined");

    private final String keyword;

    Kind(String keyword) {
      this.keyword = keyword;
    }

    public String keyword() {
      return keyword;
    }
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
