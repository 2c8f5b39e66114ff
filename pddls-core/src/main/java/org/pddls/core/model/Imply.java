package org.pddls.core.model;

/** {@code (imply φ ψ)}. */
public record Imply(Formula antecedent, Formula consequent, SourceSpan span) implements Formula {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
