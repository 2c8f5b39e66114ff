package org.pddls.core.model;

/**
 * A goal description (GD, con-GD, da-GD of the PDDL 3.1 BNF): preconditions, goals, conditions of
 * conditional effects, duration constraints and trajectory constraints. Never kept as text.
 */
public sealed interface Formula
    permits Atom, Not, And, Or, Imply, Quantified, Comparison, Preference, Timed, Modal {
  SourceSpan span();
}
