package org.pddls.core.model;

import java.util.List;

/** {@code (:durative-action name :parameters :duration :condition :effect)}; the last three may be null. */
public record DurativeAction(
    String name,
    List<TypedName> parameters,
    Formula duration,
    Formula condition,
    Effect effect,
    SourceSpan span)
    implements Structure {
  public DurativeAction {
    parameters = List.copyOf(parameters);
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
