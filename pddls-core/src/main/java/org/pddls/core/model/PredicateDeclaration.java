package org.pddls.core.model;

import java.util.List;

/** A predicate of {@code :predicates}: its name and typed parameters. */
public record PredicateDeclaration(String name, List<TypedName> parameters, SourceSpan span) {
  public PredicateDeclaration {
    parameters = List.copyOf(parameters);
  }

  public int arity() {
    return parameters.size();
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
