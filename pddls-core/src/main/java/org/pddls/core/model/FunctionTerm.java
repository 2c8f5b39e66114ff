package org.pddls.core.model;

import java.util.List;

/** A function application {@code (f t1 ... tn)} (or a 0-ary {@code f} written without parentheses). */
public record FunctionTerm(String function, List<Term> arguments, SourceSpan span)
    implements Term, NumericExpression {
  public FunctionTerm {
    arguments = List.copyOf(arguments);
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
