package org.pddls.planner.internal.task;

import java.util.BitSet;
import java.util.List;
import java.util.Objects;

/**
 * A ground planning task: fact and numeric variable names (index = id, e.g. {@code "(on a b)"},
 * {@code "(fuel t1)"}), the initial state, the actions and the goal. {@code unitCost} is true when
 * every action costs 1 (no {@code :action-costs}); a plan's cost is always the sum of its actions'
 * costs, which A* minimizes.
 */
public record GroundTask(
    List<String> facts,
    List<String> numericVariables,
    BitSet initialFacts,
    double[] initialValues,
    List<GroundAction> actions,
    Condition goal,
    boolean unitCost) {

  public GroundTask {
    facts = List.copyOf(facts);
    numericVariables = List.copyOf(numericVariables);
    initialFacts = (BitSet) initialFacts.clone();
    initialValues = initialValues.clone();
    actions = List.copyOf(actions);
    Objects.requireNonNull(goal, "goal");
    if (initialValues.length != numericVariables.size()) {
      throw new IllegalArgumentException("one initial value per numeric variable");
    }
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
