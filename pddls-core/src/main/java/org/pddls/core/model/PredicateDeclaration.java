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
}
