package org.pddls.core.model;

import java.math.BigDecimal;

/** A number as written; {@link BigDecimal} keeps its scale, so {@code 1.0} is written back as {@code 1.0}. */
public record NumberLiteral(BigDecimal value, SourceSpan span) implements NumericExpression {
  public static NumberLiteral of(String text) {
    return new NumberLiteral(new BigDecimal(text), SourceSpan.NONE);
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
