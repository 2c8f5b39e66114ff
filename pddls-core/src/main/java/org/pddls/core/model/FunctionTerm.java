package org.pddls.core.model;

import java.util.List;

/** A function application {@code (f t1 ... tn)} (or a 0-ary {@code f} written without parentheses). */
public record FunctionTerm(String function, List<Term> arguments, SourceSpan span)
    implements Term, NumericExpression {
  public FunctionTerm {
    arguments = List.copyOf(arguments);
  }
}
