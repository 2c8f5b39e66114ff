package org.pddls.core.model;

/** {@code (when φ e)}: a conditional effect. */
public record WhenEffect(Formula condition, Effect effect, SourceSpan span) implements Effect {}
