package org.pddls.planner.internal.search;

import java.util.ArrayList;
import java.util.BitSet;
import java.util.List;
import org.pddls.planner.internal.task.ConditionalEffect;
import org.pddls.planner.internal.task.GroundAction;
import org.pddls.planner.internal.task.GroundTask;
import org.pddls.planner.internal.task.NumericEffect;

/**
 * Executes a plan on a ground task with the contract's semantics, straight from the records (no code
 * shared with the search), and says why it fails.
 */
final class Simulator {

  private Simulator() {}

  /** The cost of the plan; throws AssertionError naming the first failing step or the unmet goal. */
  static double check(GroundTask task, int[] plan) {
    BitSet facts = task.initialFacts();
    double[] values = task.initialValues();
    double cost = 0;
    for (int step = 0; step < plan.length; step++) {
      GroundAction action = task.actions().get(plan[step]);
      if (!action.precondition().holds(facts, values)) {
        throw new AssertionError("step " + step + " " + action.name() + action.arguments() + ": precondition false");
      }
      double c = action.cost().evaluate(values);
      if (Double.isNaN(c)) {
        throw new AssertionError("step " + step + ": cost undefined");
      }
      cost += c;
      List<ConditionalEffect> firing = new ArrayList<>();
      for (ConditionalEffect e : action.effects()) {
        if (e.condition().holds(facts, values)) {
          firing.add(e);
        }
      }
      BitSet after = (BitSet) facts.clone();
      double[] newValues = values.clone();
      firing.forEach(e -> { for (int f : e.delete()) after.clear(f); });
      firing.forEach(e -> { for (int f : e.add()) after.set(f); });
      for (ConditionalEffect e : firing) {
        for (NumericEffect n : e.numeric()) {
          newValues[n.variable()] = n.apply(newValues[n.variable()], values);
          if (Double.isNaN(newValues[n.variable()])) {
            throw new AssertionError("step " + step + ": numeric effect undefined");
          }
        }
      }
      facts = after;
      values = newValues;
    }
    if (!task.goal().holds(facts, values)) {
      throw new AssertionError("the goal does not hold after the plan");
    }
    return cost;
  }
}
