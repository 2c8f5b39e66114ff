package org.pddls.core.model;

/** A context document named by IRI or file name, as JSON-LD's {@code "@context": "..."}. */
public record ContextReference(IriRef document, SourceSpan span) implements ContextEntry {

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
