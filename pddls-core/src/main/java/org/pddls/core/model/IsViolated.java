package org.pddls.core.model;

/** {@code (is-violated preference)} in a metric. */
public record IsViolated(String preference, SourceSpan span) implements NumericExpression {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
