package org.pddls.core.model;

import java.math.BigDecimal;

/** {@code (at time literal)}: a timed initial literal. */
public record TimedLiteral(BigDecimal time, InitElement literal, SourceSpan span) implements InitElement {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
