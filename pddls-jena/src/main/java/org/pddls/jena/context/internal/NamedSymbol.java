package org.pddls.jena.context.internal;

import org.pddls.core.model.SourceSpan;
import org.pddls.jena.context.NameKey;

/** A name to give an IRI, with where it was declared (for diagnostics). */
public record NamedSymbol(NameKey key, SourceSpan span) {}
