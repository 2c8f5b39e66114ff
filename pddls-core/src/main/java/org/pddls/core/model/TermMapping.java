package org.pddls.core.model;

/** {@code term - IRI}: the PDDLS form of a JSON-LD term definition. The term may be a keyword like {@code @vocab}. */
public record TermMapping(String term, IriRef iri, SourceSpan span) implements ContextEntry {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
