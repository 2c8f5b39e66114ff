package org.pddls.core.model;

import java.util.List;

/** {@code (forall (vars) e)}. */
public record ForallEffect(List<TypedName> variables, Effect effect, SourceSpan span) implements Effect {
  public ForallEffect {
    variables = List.copyOf(variables);
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
