package org.pddls.core.model;

import java.util.List;

/** The {@code (:context ...)} section of PDDLS: its entries in the order written. */
public record Context(List<ContextEntry> entries, SourceSpan span) {
  public Context {
    entries = List.copyOf(entries);
  }

  public List<TermMapping> termMappings() {
    return entries.stream().filter(TermMapping.class::isInstance).map(TermMapping.class::cast).toList();
  }

  public List<ContextReference> references() {
    return entries.stream()
        .filter(ContextReference.class::isInstance)
        .map(ContextReference.class::cast)
        .toList();
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
