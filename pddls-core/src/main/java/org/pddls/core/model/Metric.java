package org.pddls.core.model;

/** {@code (:metric minimize|maximize expression)}. */
public record Metric(Optimization optimization, NumericExpression expression, SourceSpan span) {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
