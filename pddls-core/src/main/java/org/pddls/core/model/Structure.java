package org.pddls.core.model;

/** A structure of a domain: an action, a durative action or a derived predicate. */
public sealed interface Structure permits Action, DurativeAction, DerivedPredicate {
  String name();

  SourceSpan span();
}
