package org.pddls.planner.internal.task;

import java.util.Objects;

/**
 * A ground axiom, one rule of a derived predicate: in every state, {@code head} holds when
 * {@code condition} does. Axioms are evaluated layer by layer, lowest first, each layer to its least
 * fixpoint; a condition may require a fact of its own layer only positively, and may negate facts of
 * lower layers, which are complete by then (negation as failure, the stratified semantics of PDDL 2.2).
 */
public record GroundAxiom(int head, Condition condition, int layer) {

  public GroundAxiom {
    Objects.requireNonNull(condition, "condition");
    if (layer < 0) {
      throw new IllegalArgumentException("layers are numbered from 0");
    }
  }
}
