package org.pddls.core.model;

/** {@code (not (p ...))} as an effect: the atom becomes false. */
public record Delete(Atom atom, SourceSpan span) implements Effect {}
