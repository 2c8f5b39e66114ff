package org.pddls.core.model;

/**
 * {@code (op left right)} with op one of {@code = < > <= >=}. Equality of objects ({@code (= ?x ?y)}) and
 * numeric comparison share this record: which one {@code (= (f) (g))} is depends on the declarations of
 * {@code f} and {@code g}, and the checker knows them.
 */
public record Comparison(String operator, Expression left, Expression right, SourceSpan span)
    implements Formula {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
