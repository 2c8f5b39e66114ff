package org.pddls.core.model;

/**
 * Anything that denotes a value: an object ({@link Term}) or a number ({@link NumericExpression}). A
 * {@link FunctionTerm} is both, since {@code (f ?x)} is an object fluent or a numeric fluent depending on the
 * declaration of {@code f}; the parser does not guess, the checker decides.
 */
public sealed interface Expression permits Term, NumericExpression {
  SourceSpan span();
}
