package org.pddls.core.model;

import java.math.BigDecimal;
import java.util.List;

/**
 * A PDDL3 trajectory constraint: {@code always, sometime, at-most-once, sometime-after, sometime-before}
 * (formulas only), {@code within n, hold-after n, always-within n, hold-during n m} (numbers first).
 */
public record Modal(String operator, List<BigDecimal> numbers, List<Formula> operands, SourceSpan span)
    implements Formula {
  public Modal {
    numbers = List.copyOf(numbers);
    operands = List.copyOf(operands);
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
