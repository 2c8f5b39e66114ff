package org.pddls.planner.internal.search;

import java.util.Arrays;
import org.pddls.planner.PlanningResult.NoPlanReason;

/**
 * Eager best-first search on f = g + w·h, ties broken by lower h, then first in: weighted A* with
 * h_FF (w ≥ 1), or A* with h_max (w = 1, optimal). A state reached again more cheaply gets its new
 * parent and is queued again (reopened), so A* stays optimal with inconsistent costs too; outdated
 * queue entries are recognized by a version number per state. The goal test happens at expansion.
 */
final class EagerSearch {

  private final SearchSpace space;
  private final Evaluator heuristic;
  private final double weight;
  /** Successors whose g reaches it are pruned: the cost of the best plan known (anytime search). */
  private final double bound;
  private double[] h = new double[1024];
  private int[] version = new int[1024];

  EagerSearch(SearchSpace space, Evaluator heuristic, double weight) {
    this(space, heuristic, weight, Double.POSITIVE_INFINITY);
  }

  EagerSearch(SearchSpace space, Evaluator heuristic, double weight, double bound) {
    this.space = space;
    this.heuristic = heuristic;
    this.weight = weight;
    this.bound = bound;
  }

  SearchResult run() {
    CompiledTask task = space.task;
    StateRegistry registry = space.registry;
    long[] state = space.newState();
    double[] values = space.newValues();
    long[] next = space.newState();
    double[] nextValues = space.newValues();
    int init = registry.insert(task.initialWords, task.initialValues);
    double h0 = evaluate(init, task.initialWords, task.initialValues);
    if (h0 == Evaluator.INFINITE) {
      return space.initialDeadEnd();
    }
    OpenList open = new OpenList();
    open.push(weight * h0, h0, (long) init << 32);
    IntList applicable = new IntList(256);
    while (!open.isEmpty()) {
      NoPlanReason limit = space.limitReached();
      if (limit != null) {
        return space.limit(limit);
      }
      long entry = open.pop();
      int id = (int) (entry >>> 32);
      if ((int) entry != version[id]) {
        continue;
      }
      registry.load(id, state, values);
      if (task.isGoal(state, values)) {
        return space.found(id);
      }
      space.expanded++;
      double g = registry.g(id);
      space.generator.applicable(state, values, applicable);
      for (int i = 0; i < applicable.size(); i++) {
        int a = applicable.get(i);
        if (!space.transition.apply(a, state, values, next, nextValues)) {
          continue;
        }
        space.generated++;
        double successorG = g + task.cost(a, values);
        if (successorG >= bound) {
          continue;
        }
        int found = registry.insert(next, nextValues);
        int successor;
        if (found >= 0) {
          successor = found;
          registry.setParent(successor, id, a, successorG);
          if (evaluate(successor, next, nextValues) == Evaluator.INFINITE) {
            continue;
          }
          // A large task evaluates thousands of successors per expansion: the limits hold within one.
          NoPlanReason within = space.limitReached();
          if (within != null) {
            return space.limit(within);
          }
        } else {
          successor = -found - 1;
          if (successor == init || h[successor] == Evaluator.INFINITE
              || !(successorG < registry.g(successor))) {
            continue;
          }
          registry.setParent(successor, id, a, successorG);
          version[successor]++;
        }
        double hs = h[successor];
        open.push(successorG + weight * hs, hs, ((long) successor << 32) | (version[successor] & 0xFFFFFFFFL));
      }
    }
    return space.exhausted();
  }

  private double evaluate(int id, long[] state, double[] values) {
    if (id >= h.length) {
      int grown = Math.max(id + 1, h.length * 2);
      h = Arrays.copyOf(h, grown);
      version = Arrays.copyOf(version, grown);
    }
    double value = heuristic.evaluate(state, values);
    space.evaluated();
    h[id] = value;
    version[id] = 0;
    return value;
  }
}
