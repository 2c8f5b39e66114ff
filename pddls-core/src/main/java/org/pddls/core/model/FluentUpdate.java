package org.pddls.core.model;

/**
 * {@code (op (f ...) value)} with op one of {@code assign increase decrease scale-up scale-down}. For an
 * object fluent the value is a term or {@code undefined}; a continuous effect uses {@code #t} in the value.
 */
public record FluentUpdate(String operator, FunctionTerm target, Expression value, SourceSpan span)
    implements Effect {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
