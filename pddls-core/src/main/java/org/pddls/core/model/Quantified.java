package org.pddls.core.model;

import java.util.List;

/** {@code (exists (vars) φ)} or {@code (forall (vars) φ)}. */
public record Quantified(Quantifier quantifier, List<TypedName> variables, Formula body, SourceSpan span)
    implements Formula {
  public Quantified {
    variables = List.copyOf(variables);
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
