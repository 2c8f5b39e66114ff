package org.pddls.core.model;

import java.util.List;

/** An atomic formula {@code (p t1 ... tn)}: a condition, an add effect, or a fact of the initial state. */
public record Atom(String predicate, List<Term> arguments, SourceSpan span)
    implements Formula, Effect, InitElement {
  public Atom {
    arguments = List.copyOf(arguments);
  }

  public static Atom of(String predicate, String... arguments) {
    return new Atom(
        predicate,
        java.util.Arrays.stream(arguments)
            .map(a -> a.startsWith("?") ? (Term) Variable.of(a) : ObjectName.of(a))
            .toList(),
        SourceSpan.NONE);
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
