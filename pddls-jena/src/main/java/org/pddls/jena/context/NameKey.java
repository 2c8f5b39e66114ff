package org.pddls.jena.context;

import java.util.Objects;

/** A PDDLS name of one kind, as declared (case kept). */
public record NameKey(SymbolKind kind, String name) {
  public NameKey {
    Objects.requireNonNull(kind, "kind");
    Objects.requireNonNull(name, "name");
  }
}
