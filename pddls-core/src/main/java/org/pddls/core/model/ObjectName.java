package org.pddls.core.model;

/** A reference to an object of a problem or a constant of a domain. */
public record ObjectName(String name, SourceSpan span) implements Term {
  public static ObjectName of(String name) {
    return new ObjectName(name, SourceSpan.NONE);
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
