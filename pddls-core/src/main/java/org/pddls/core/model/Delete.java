package org.pddls.core.model;

/** {@code (not (p ...))} as an effect: the atom becomes false. */
public record Delete(Atom atom, SourceSpan span) implements Effect {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
