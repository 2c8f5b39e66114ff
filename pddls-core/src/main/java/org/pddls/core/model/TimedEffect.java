package org.pddls.core.model;

/** {@code (at start e)} or {@code (at end e)} in a durative action. */
public record TimedEffect(TimeSpecifier when, Effect effect, SourceSpan span) implements Effect {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
