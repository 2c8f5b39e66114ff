package org.pddls.planner.internal.search;

/**
 * A heuristic: an estimate of the cost from a state to the goal, {@link #INFINITE} for a state proved
 * to be a dead end. An evaluator may also name preferred operators (helpful actions) of the state it
 * evaluated last.
 */
interface Evaluator {

  double INFINITE = Double.POSITIVE_INFINITY;

  double evaluate(long[] state, double[] values);

  /** Whether the last evaluation found the action preferred; false for evaluators without any. */
  default boolean isPreferred(int action) {
    return false;
  }
}
