package org.pddls.core.model;

import java.util.List;

/** {@code (or φ1 ... φn)}. */
public record Or(List<Formula> operands, SourceSpan span) implements Formula {
  public Or {
    operands = List.copyOf(operands);
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
