package org.pddls.core.model;

/** {@code (at start e)} or {@code (at end e)} in a durative action. */
public record TimedEffect(TimeSpecifier when, Effect effect, SourceSpan span) implements Effect {}
