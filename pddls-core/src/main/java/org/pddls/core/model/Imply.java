package org.pddls.core.model;

/** {@code (imply φ ψ)}. */
public record Imply(Formula antecedent, Formula consequent, SourceSpan span) implements Formula {}
