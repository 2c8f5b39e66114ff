package org.pddls.planner.internal.task;

import java.util.BitSet;
import java.util.List;
import java.util.Objects;

/**
 * A ground planning task: fact and numeric variable names (index = id, e.g. {@code "(on a b)"},
 * {@code "(fuel t1)"}), the initial state, the actions and the goal. {@code unitCost} is true when
 * every action costs 1 (no {@code :action-costs}); a plan's cost is always the sum of its actions'
 * costs, which A* minimizes. {@code axioms}, sorted by layer, derive their head facts in every state:
 * {@code initialFacts} holds none of them, and the search computes them in each state it reaches, the
 * initial one too, so that what an action's effect says about a head does not last (as in the
 * validator, and as PDDL 2.2 forbids such effects anyway).
 */
public record GroundTask(
    List<String> facts,
    List<String> numericVariables,
    BitSet initialFacts,
    double[] initialValues,
    List<GroundAction> actions,
    Condition goal,
    boolean unitCost,
    List<GroundAxiom> axioms) {

  public GroundTask {
    facts = List.copyOf(facts);
    numericVariables = List.copyOf(numericVariables);
    initialFacts = (BitSet) initialFacts.clone();
    initialValues = initialValues.clone();
    actions = List.copyOf(actions);
    Objects.requireNonNull(goal, "goal");
    axioms = List.copyOf(axioms);
    for (int i = 1; i < axioms.size(); i++) {
      if (axioms.get(i).layer() < axioms.get(i - 1).layer()) {
        throw new IllegalArgumentException("axioms sorted by layer");
      }
    }
    if (initialValues.length != numericVariables.size()) {
      throw new IllegalArgumentException("one initial value per numeric variable");
    }
  }

  /** A task without derived predicates. */
  public GroundTask(List<String> facts, List<String> numericVariables, BitSet initialFacts,
      double[] initialValues, List<GroundAction> actions, Condition goal, boolean unitCost) {
    this(facts, numericVariables, initialFacts, initialValues, actions, goal, unitCost, List.of());
  }

  @Override
  public BitSet initialFacts() {
    return (BitSet) initialFacts.clone();
  }

  @Override
  public double[] initialValues() {
    return initialValues.clone();
  }
}
