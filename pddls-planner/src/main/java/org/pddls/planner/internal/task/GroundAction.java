package org.pddls.planner.internal.task;

import java.util.List;
import java.util.Objects;

/**
 * A ground action. {@code name} and {@code arguments} are the domain's action and the objects bound to
 * its parameters, as a plan step prints them. {@code cost} is the action's cost (1 in unit-cost tasks;
 * the {@code total-cost} increase otherwise, possibly reading static fluents' values — the grounder
 * folds those to constants where it can). An {@code auxiliary} action is one the grounder made up (to
 * reach a disjunctive goal, say): the search may use it, a plan never shows it.
 */
public record GroundAction(
    String name,
    List<String> arguments,
    Condition precondition,
    List<ConditionalEffect> effects,
    NumericExpr cost,
    boolean auxiliary) {

  public GroundAction {
    Objects.requireNonNull(name, "name");
    arguments = List.copyOf(arguments);
    Objects.requireNonNull(precondition, "precondition");
    effects = List.copyOf(effects);
    Objects.requireNonNull(cost, "cost");
  }
}
