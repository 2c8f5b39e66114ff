package org.pddls.planner.internal.search;

/**
 * h_max: the most costly goal fact, each fact costing its cheapest operator, each operator its base
 * cost plus its most costly precondition. Admissible (numeric goals are left out), for A*.
 */
final class MaxHeuristic extends RelaxedExploration {

  MaxHeuristic(RelaxedTask relaxed, CostType costType) {
    super(relaxed, costType);
  }

  @Override
  boolean additive() {
    return false;
  }

  @Override
  double estimate(long[] state, double[] values) {
    double h = 0;
    for (int g : relaxed.goal) {
      h = Math.max(h, factCost[g]);
    }
    return h;
  }

  @Override
  double satisfied(double[] values) {
    return 0.0;
  }
}
