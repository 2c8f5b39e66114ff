package org.pddls.core.model;

/** {@code (at start φ)}, {@code (at end φ)}, {@code (over all φ)}; {@code (at end φ)} also in constraints. */
public record Timed(TimeSpecifier when, Formula body, SourceSpan span) implements Formula {}
