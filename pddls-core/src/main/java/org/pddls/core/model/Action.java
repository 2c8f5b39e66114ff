package org.pddls.core.model;

import java.util.List;

/** {@code (:action name :parameters (...) :precondition φ :effect e)}; precondition and effect may be null. */
public record Action(
    String name, List<TypedName> parameters, Formula precondition, Effect effect, SourceSpan span)
    implements Structure {
  public Action {
    parameters = List.copyOf(parameters);
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
