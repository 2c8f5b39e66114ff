package org.pddls.core.model;

import java.util.List;

/** {@code (and e1 ... en)} as an effect; {@code ()} is the empty one. */
public record AndEffect(List<Effect> effects, SourceSpan span) implements Effect {
  public AndEffect {
    effects = List.copyOf(effects);
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
