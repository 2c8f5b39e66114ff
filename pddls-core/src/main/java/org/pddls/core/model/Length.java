package org.pddls.core.model;

/** {@code (:length (:serial n) (:parallel m))} of PDDL 1.2; either bound may be null. */
public record Length(Integer serial, Integer parallel, SourceSpan span) {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
