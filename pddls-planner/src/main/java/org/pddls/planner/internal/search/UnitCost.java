package org.pddls.planner.internal.search;

/**
 * Whether every action of the task costs 1 (also a task without action costs): there LAMA 2011 counts
 * actions in its heuristics, elsewhere their cost + 1.
 */
final class UnitCost {

  private UnitCost() {}

  static boolean of(CompiledTask task) {
    if (task.hasDynamicCosts) {
      return false;
    }
    for (double c : task.constantCost) {
      if (c != 1.0) {
        return false;
      }
    }
    return true;
  }
}
