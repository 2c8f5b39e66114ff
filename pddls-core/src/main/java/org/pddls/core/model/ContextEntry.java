package org.pddls.core.model;

/** One entry of a {@code :context}: a term mapping or a reference to a context document. */
public sealed interface ContextEntry permits TermMapping, ContextReference {
  SourceSpan span();
}
