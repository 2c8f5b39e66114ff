package org.pddls.core.model;

/** {@code (= (f ...) value)} in an initial state: a number, or an object for an object fluent. */
public record FluentAssignment(FunctionTerm function, Expression value, SourceSpan span)
    implements InitElement {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
