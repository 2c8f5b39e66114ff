package org.pddls.core.model;

/** {@code (at start φ)}, {@code (at end φ)}, {@code (over all φ)}; {@code (at end φ)} also in constraints. */
public record Timed(TimeSpecifier when, Formula body, SourceSpan span) implements Formula {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
