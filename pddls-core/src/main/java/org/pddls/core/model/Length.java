package org.pddls.core.model;

/** {@code (:length (:serial n) (:parallel m))} of PDDL 1.2; either bound may be null. */
public record Length(Integer serial, Integer parallel, SourceSpan span) {}
