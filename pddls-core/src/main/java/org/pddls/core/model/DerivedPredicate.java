package org.pddls.core.model;

import java.util.List;

/** {@code (:derived (p ?x - t ...) φ)}: an axiom defining predicate {@code p}. */
public record DerivedPredicate(String predicate, List<TypedName> parameters, Formula body, SourceSpan span)
    implements Structure {
  public DerivedPredicate {
    parameters = List.copyOf(parameters);
  }

  @Override
  public String name() {
    return predicate;
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
