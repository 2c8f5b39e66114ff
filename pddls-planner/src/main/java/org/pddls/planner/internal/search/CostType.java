package org.pddls.planner.internal.search;

/** How an action's cost enters a heuristic, as Fast Downward's cost types. */
enum CostType {
  /** Every action costs 1 (unit-cost tasks). */
  ONE,
  /** cost + 1, as LAMA's first iteration: cost-sensitive, yet zero-cost actions still count. */
  PLUS_ONE,
  /** The action's cost (for f = g + w·h and the admissible h_max). */
  NORMAL;

  double of(double cost) {
    return switch (this) {
      case ONE -> 1.0;
      case PLUS_ONE -> Math.max(0.0, cost) + 1.0;
      case NORMAL -> Math.max(0.0, cost);
    };
  }
}
