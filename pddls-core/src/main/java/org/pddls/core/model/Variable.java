package org.pddls.core.model;

/** A variable, its name written with the leading {@code ?}. */
public record Variable(String name, SourceSpan span) implements Term {
  public static Variable of(String name) {
    return new Variable(name, SourceSpan.NONE);
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
