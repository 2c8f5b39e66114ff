package org.pddls.core.model;

/** A variable, its name written with the leading {@code ?}. */
public record Variable(String name, SourceSpan span) implements Term {
  public static Variable of(String name) {
    return new Variable(name, SourceSpan.NONE);
  }
}
