package org.pddls.core.model;

import java.util.List;

/**
 * A function of {@code :functions}: name, typed parameters and the type after {@code -} ({@code number} or
 * an object type for an object fluent), or {@code null} when none was written (PDDL 2.1: number).
 */
public record FunctionDeclaration(String name, List<TypedName> parameters, Type type, SourceSpan span) {
  public FunctionDeclaration {
    parameters = List.copyOf(parameters);
  }

  public int arity() {
    return parameters.size();
  }

  /** True unless the function is declared with an object type. */
  public boolean isNumeric() {
    return type == null || (type instanceof Type.Primitive p && PddlNames.same(p.name(), "number"));
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
