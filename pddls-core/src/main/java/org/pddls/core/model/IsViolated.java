package org.pddls.core.model;

/** {@code (is-violated preference)} in a metric. */
public record IsViolated(String preference, SourceSpan span) implements NumericExpression {}
