package org.pddls.core.model;

/** A term of an atomic formula: a variable, an object or constant name, or an object fluent. */
public sealed interface Term extends Expression permits Variable, ObjectName, FunctionTerm {}
