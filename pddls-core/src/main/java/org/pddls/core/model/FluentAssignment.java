package org.pddls.core.model;

/** {@code (= (f ...) value)} in an initial state: a number, or an object for an object fluent. */
public record FluentAssignment(FunctionTerm function, Expression value, SourceSpan span)
    implements InitElement {}
