package org.pddls.core.model;

/** A context document named by IRI or file name, as JSON-LD's {@code "@context": "..."}. */
public record ContextReference(IriRef document, SourceSpan span) implements ContextEntry {}
