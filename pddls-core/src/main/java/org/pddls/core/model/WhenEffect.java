package org.pddls.core.model;

/** {@code (when φ e)}: a conditional effect. */
public record WhenEffect(Formula condition, Effect effect, SourceSpan span) implements Effect {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
