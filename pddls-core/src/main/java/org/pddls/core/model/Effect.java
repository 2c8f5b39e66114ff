package org.pddls.core.model;

/** An effect of an action (effect, c-effect, p-effect, da-effect, timed-effect of the BNF). */
public sealed interface Effect
    permits Atom, Delete, AndEffect, ForallEffect, WhenEffect, FluentUpdate, TimedEffect {
  SourceSpan span();
}
