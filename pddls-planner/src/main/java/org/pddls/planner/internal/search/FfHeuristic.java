package org.pddls.planner.internal.search;

import java.util.Arrays;

/**
 * h_FF: the cost of a relaxed plan, extracted backwards from the goal facts along the h_add cheapest
 * supporters (each action counted once), plus one per numeric goal condition not yet true. The actions
 * of the relaxed plan that are applicable in the state are its preferred operators (helpful actions).
 */
final class FfHeuristic extends AdditiveHeuristic {

  private final int[] markStamp;
  private final int[] actionStamp;
  private final int[] preferredStamp;
  private final int[] stack;

  FfHeuristic(RelaxedTask relaxed, CostType costType) {
    super(relaxed, costType);
    markStamp = new int[relaxed.factCount];
    actionStamp = new int[task.actionCount];
    preferredStamp = new int[task.actionCount];
    stack = new int[relaxed.factCount + 1];
  }

  @Override
  double estimate(long[] state, double[] values) {
    return relaxedPlanCost(state) + numericGoalsLeft(values);
  }

  /** Sum of the costs of the actions of the relaxed plan; marks its applicable ones as preferred. */
  private double relaxedPlanCost(long[] state) {
    int s = stamp;
    int top = 0;
    double h = 0;
    for (int g : relaxed.goal) {
      if (!relaxed.holds(state, g) && markStamp[g] != s) {
        markStamp[g] = s;
        stack[top++] = g;
      }
    }
    while (top > 0) {
      int f = stack[--top];
      int o = supporter[f];
      int a = relaxed.action[o];
      if (a != RelaxedTask.AXIOM && actionStamp[a] != s) {
        actionStamp[a] = s;
        h += baseCost[o];
      }
      boolean applicableNow = true;
      for (int i = relaxed.preStart[o], end = relaxed.preStart[o + 1]; i < end; i++) {
        int p = relaxed.pre[i];
        if (!relaxed.holds(state, p)) {
          applicableNow = false;
          if (markStamp[p] != s) {
            markStamp[p] = s;
            stack[top++] = p;
          }
        }
      }
      if (applicableNow && a != RelaxedTask.AXIOM) {
        preferredStamp[a] = s;
      }
    }
    return h;
  }

  /** Whether the last evaluation found the action helpful (in the relaxed plan, applicable now). */
  @Override
  public boolean isPreferred(int action) {
    return preferredStamp[action] == stamp;
  }

  @Override
  void resetStamps() {
    super.resetStamps();
    Arrays.fill(markStamp, 0);
    Arrays.fill(actionStamp, 0);
    Arrays.fill(preferredStamp, 0);
  }
}
