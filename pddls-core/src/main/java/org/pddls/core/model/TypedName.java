package org.pddls.core.model;

/**
 * One entry of a typed list: a name (or a variable, written with its {@code ?}) and its type, or {@code null}
 * when the list gave none. "No type" and "{@code - object}" are kept apart so the writer gives back what was
 * written.
 */
public record TypedName(String name, Type type, SourceSpan span) {

  public static TypedName of(String name, String type) {
    return new TypedName(name, type == null ? null : Type.of(type), SourceSpan.NONE);
  }

  public boolean hasType() {
    return type != null;
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
