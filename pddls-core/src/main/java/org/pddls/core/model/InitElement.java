package org.pddls.core.model;

/** One element of a problem's {@code :init}. */
public sealed interface InitElement permits Atom, Not, FluentAssignment, TimedLiteral {
  SourceSpan span();
}
