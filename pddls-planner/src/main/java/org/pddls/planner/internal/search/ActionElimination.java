package org.pddls.planner.internal.search;

import java.util.Arrays;
import org.pddls.planner.internal.Deadline;

/**
 * Plan action elimination (Fink and Yang 1992; Nakhost and Müller 2010): a step is dropped when the plan
 * without it, and without the later steps that then no longer apply, still reaches the goal at no greater
 * cost. A search's plan often carries such detours (an action undone later, a fact achieved twice); the
 * plan that comes out is valid by construction, since every candidate is executed from the initial state.
 * Steps are tried from the first to the last, each against the plan as it stands, until a whole pass drops
 * nothing.
 */
final class ActionElimination {

  private final CompiledTask task;
  private final Transition transition;
  private final long[][] states;
  private final double[][] values;

  ActionElimination(CompiledTask task) {
    this.task = task;
    this.transition = new Transition(task);
    this.states = new long[2][task.words];
    this.values = new double[2][task.numericCount];
  }

  /** The plan with redundant steps removed (the plan itself when none is), or as far as {@code deadline} let. */
  int[] shorten(int[] plan, Deadline deadline) {
    int[] current = plan;
    double cost = cost(current);
    boolean dropped = true;
    while (dropped && !deadline.passed()) {
      dropped = false;
      for (int i = 0; i < current.length && !deadline.passed(); i++) {
        int[] candidate = without(current, i);
        if (candidate != null) {
          double candidateCost = cost(candidate);
          if (candidateCost <= cost) {
            current = candidate;
            cost = candidateCost;
            dropped = true;
            i--; // the step now at i has not been tried in this plan
          }
        }
      }
    }
    return current;
  }

  /**
   * The plan without step {@code skip} and without every later step that no longer applies, when it reaches
   * the goal; else null.
   */
  private int[] without(int[] plan, int skip) {
    int[] kept = new int[plan.length - 1];
    int size = 0;
    int at = load();
    for (int i = 0; i < plan.length; i++) {
      if (i == skip) {
        continue;
      }
      int next = 1 - at;
      if (applicable(plan[i], at) && transition.apply(plan[i], states[at], values[at], states[next], values[next])) {
        kept[size++] = plan[i];
        at = next;
      } else if (i < skip) {
        return null; // cannot happen for a valid plan; refuse rather than change the prefix
      }
    }
    if (!task.isGoal(states[at], values[at])) {
      return null;
    }
    return Arrays.copyOf(kept, size);
  }

  /** The plan's cost from the initial state; infinite when a step does not apply. */
  double cost(int[] plan) {
    int at = load();
    double cost = 0;
    for (int a : plan) {
      int next = 1 - at;
      if (!applicable(a, at)) {
        return Double.POSITIVE_INFINITY;
      }
      double c = task.cost(a, values[at]);
      if (!transition.apply(a, states[at], values[at], states[next], values[next])) {
        return Double.POSITIVE_INFINITY;
      }
      cost += c;
      at = next;
    }
    return cost;
  }

  private int load() {
    System.arraycopy(task.initialWords, 0, states[0], 0, task.words);
    System.arraycopy(task.initialValues, 0, values[0], 0, task.numericCount);
    return 0;
  }

  private boolean applicable(int action, int at) {
    return task.applicable(action, states[at], values[at]);
  }
}
