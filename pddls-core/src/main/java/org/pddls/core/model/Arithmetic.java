package org.pddls.core.model;

import java.util.List;

/** {@code (op e1 ... en)} with op one of {@code + - * /}; {@code (- e)} is negation. */
public record Arithmetic(String operator, List<NumericExpression> operands, SourceSpan span)
    implements NumericExpression {
  public Arithmetic {
    operands = List.copyOf(operands);
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
