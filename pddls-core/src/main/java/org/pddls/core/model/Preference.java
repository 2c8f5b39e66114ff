package org.pddls.core.model;

/** {@code (preference name φ)} of PDDL3; {@code name} is {@code null} for an anonymous preference. */
public record Preference(String name, Formula body, SourceSpan span) implements Formula {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
