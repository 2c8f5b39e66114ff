package org.pddls.core.model;

import java.util.List;

/** {@code (and e1 ... en)} as an effect; {@code ()} is the empty one. */
public record AndEffect(List<Effect> effects, SourceSpan span) implements Effect {
  public AndEffect {
    effects = List.copyOf(effects);
  }
}
