package org.pddls.planner.internal.search;

/**
 * h_add: the sum of the goal facts' costs, each fact costing its cheapest operator, each operator its
 * base cost plus the sum of its preconditions' costs; plus one per numeric goal condition not yet true.
 * Not admissible. Its cheapest supporters ({@link #supporter}) are what {@link FfHeuristic} extracts
 * its relaxed plan from.
 */
class AdditiveHeuristic extends RelaxedExploration {

  AdditiveHeuristic(RelaxedTask relaxed, CostType costType) {
    super(relaxed, costType);
  }

  @Override
  final boolean additive() {
    return true;
  }

  @Override
  double estimate(long[] state, double[] values) {
    double h = 0;
    for (int g : relaxed.goal) {
      h += factCost[g];
    }
    return h + numericGoalsLeft(values);
  }

  @Override
  final double satisfied(double[] values) {
    return numericGoalsLeft(values);
  }
}
