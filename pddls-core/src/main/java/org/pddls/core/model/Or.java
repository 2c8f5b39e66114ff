package org.pddls.core.model;

import java.util.List;

/** {@code (or φ1 ... φn)}. */
public record Or(List<Formula> operands, SourceSpan span) implements Formula {
  public Or {
    operands = List.copyOf(operands);
  }
}
