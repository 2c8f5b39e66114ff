package org.pddls.core.model;

import java.util.List;

/** {@code (forall (vars) e)}. */
public record ForallEffect(List<TypedName> variables, Effect effect, SourceSpan span) implements Effect {
  public ForallEffect {
    variables = List.copyOf(variables);
  }
}
