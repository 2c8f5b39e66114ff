package org.pddls.core.model;

import java.util.List;

/** {@code (and φ1 ... φn)}; the empty conjunction is also what {@code ()} means as a precondition. */
public record And(List<Formula> operands, SourceSpan span) implements Formula {
  public And {
    operands = List.copyOf(operands);
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
