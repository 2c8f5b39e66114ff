package org.pddls.core.model;

/** {@code (preference name φ)} of PDDL3; {@code name} is {@code null} for an anonymous preference. */
public record Preference(String name, Formula body, SourceSpan span) implements Formula {}
