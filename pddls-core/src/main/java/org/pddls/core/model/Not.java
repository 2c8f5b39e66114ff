package org.pddls.core.model;

/** {@code (not φ)}; in an initial state only around an atom (a negative literal of PDDL 3.1). */
public record Not(Formula operand, SourceSpan span) implements Formula, InitElement {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
