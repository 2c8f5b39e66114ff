package org.pddls.core.model;

/** {@code (:metric minimize|maximize expression)}. */
public record Metric(Optimization optimization, NumericExpression expression, SourceSpan span) {}
