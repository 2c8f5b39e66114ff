package org.pddls.planner.internal.search;

import org.pddls.planner.PlanningResult.NoPlanReason;

/**
 * Lazy greedy best-first search with h_FF and helpful actions, as Fast Downward's lazy_greedy in
 * lama-first: a successor enters the open lists with its parent's h and is evaluated only when it is
 * taken out. Two open lists alternate, all successors and only the helpful ones; each time h reaches a
 * new minimum the helpful list gets 1000 turns ahead (boosting), which is what makes helpful actions
 * pay off on large tasks. No state is expanded twice, so an empty open list proves unsolvability.
 */
final class LazyGreedySearch {

  private static final int BOOST = 1000;

  private final SearchSpace space;
  private final RelaxedHeuristic heuristic;

  LazyGreedySearch(SearchSpace space, RelaxedHeuristic heuristic) {
    this.space = space;
    this.heuristic = heuristic;
  }

  SearchResult run() {
    CompiledTask task = space.task;
    StateRegistry registry = space.registry;
    long[] state = space.newState();
    double[] values = space.newValues();
    long[] next = space.newState();
    double[] nextValues = space.newValues();
    System.arraycopy(task.initialWords, 0, state, 0, state.length);
    System.arraycopy(task.initialValues, 0, values, 0, values.length);
    int current = registry.insert(state, values);
    if (task.isGoal(state, values)) {
      return space.found(current);
    }
    double currentH = heuristic.evaluate(state, values);
    space.evaluated++;
    if (currentH == RelaxedHeuristic.INFINITE) {
      return space.initialDeadEnd();
    }
    double best = currentH;
    BucketOpenList all = new BucketOpenList();
    BucketOpenList helpful = new BucketOpenList();
    int allPriority = 0;
    int helpfulPriority = 0;
    IntList applicable = new IntList(256);
    while (true) {
      space.expanded++;
      space.generator.applicable(state, values, applicable);
      long parentBits = (long) current << 32;
      for (int i = 0; i < applicable.size(); i++) {
        int a = applicable.get(i);
        long entry = parentBits | a;
        all.push(currentH, entry);
        if (heuristic.isPreferred(a)) {
          helpful.push(currentH, entry);
        }
        space.generated++;
      }
      while (true) {
        NoPlanReason limit = space.limitReached();
        if (limit != null) {
          return space.limit(limit);
        }
        BucketOpenList from;
        if (helpful.isEmpty() && all.isEmpty()) {
          return space.exhausted();
        } else if (helpful.isEmpty() || (!all.isEmpty() && allPriority <= helpfulPriority)) {
          from = all;
          allPriority++;
        } else {
          from = helpful;
          helpfulPriority++;
        }
        long entry = from.pop();
        int parent = (int) (entry >>> 32);
        int action = (int) entry;
        registry.load(parent, state, values);
        if (!space.transition.apply(action, state, values, next, nextValues)) {
          continue;
        }
        int id = registry.insert(next, nextValues);
        if (id < 0) {
          continue;
        }
        registry.setParent(id, parent, action, registry.g(parent) + task.cost(action, values));
        long[] swap = state;
        state = next;
        next = swap;
        double[] swapValues = values;
        values = nextValues;
        nextValues = swapValues;
        if (task.isGoal(state, values)) {
          return space.found(id);
        }
        double h = heuristic.evaluate(state, values);
        space.evaluated++;
        if (h == RelaxedHeuristic.INFINITE) {
          continue;
        }
        if (h < best) {
          best = h;
          helpfulPriority -= BOOST;
        }
        current = id;
        currentH = h;
        break;
      }
    }
  }
}
