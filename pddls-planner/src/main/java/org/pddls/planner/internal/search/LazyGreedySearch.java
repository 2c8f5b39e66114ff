package org.pddls.planner.internal.search;


/**
 * Lazy greedy best-first search with h_FF and helpful actions, as Fast Downward's lazy_greedy in
 * lama-first: a successor enters the open lists with its parent's h and is evaluated only when it is
 * taken out. Two open lists alternate, all successors and only the preferred ones; each time h reaches
 * a new minimum the preferred list gets {@value #BOOST} turns ahead (boosting), which is what makes
 * helpful actions pay off on large tasks.
 *
 * <p>The loop has two steps: {@link #generateSuccessors} queues (parent, action) entries for the
 * current state, and {@link #fetchNext} takes entries out until one yields a new, not dead-end state,
 * which becomes current. Invariants between the steps:
 * <ul>
 *   <li>{@code state}/{@code values} hold the current state, registered as {@code current}, evaluated
 *       once with h = {@code currentH} (finite), and the evaluator's preferred operators are its own;
 *   <li>every entry in the open lists names a registered, expanded parent; entries are keyed by the
 *       parent's h, so the lists need no re-evaluation;
 *   <li>no state is expanded twice (the registry refuses duplicates before evaluation), so empty open
 *       lists prove unsolvability;
 *   <li>{@code best} is the least h evaluated so far.
 * </ul>
 */
final class LazyGreedySearch {

  private static final int BOOST = 1000;

  private final SearchSpace space;
  private final Evaluator heuristic;
  private final CompiledTask task;
  private final StateRegistry registry;
  private final BucketOpenList all = new BucketOpenList();
  private final BucketOpenList preferred = new BucketOpenList();
  private final IntList applicable = new IntList(256);
  private LazySuccessors states;
  private int current;
  private double currentH;
  private double best;
  private int allPriority;
  private int preferredPriority;
  /** The answer, once the search has one. */
  private SearchResult result;

  LazyGreedySearch(SearchSpace space, Evaluator heuristic) {
    this.space = space;
    this.heuristic = heuristic;
    this.task = space.task;
    this.registry = space.registry;
  }

  SearchResult run() {
    if (!start()) {
      return result;
    }
    while (true) {
      generateSuccessors();
      if (!fetchNext()) {
        return result;
      }
    }
  }

  /** Registers and evaluates the initial state; false when that already answers (goal or dead end). */
  private boolean start() {
    states = new LazySuccessors(space);
    current = states.initial();
    if (task.isGoal(states.state, states.values)) {
      result = space.found(current);
      return false;
    }
    currentH = heuristic.evaluate(states.state, states.values);
    space.evaluated();
    if (currentH == Evaluator.INFINITE) {
      result = space.initialDeadEnd();
      return false;
    }
    best = currentH;
    return true;
  }

  /** Expands the current state: one entry per applicable action, keyed by the current h. */
  private void generateSuccessors() {
    space.expanded++;
    space.generator.applicable(states.state, states.values, applicable);
    long parentBits = (long) current << 32;
    for (int i = 0; i < applicable.size(); i++) {
      int a = applicable.get(i);
      long entry = parentBits | a;
      all.push(currentH, entry);
      if (heuristic.isPreferred(a)) {
        preferred.push(currentH, entry);
      }
      space.generated++;
    }
  }

  /**
   * Takes entries until one gives a new state that is neither a goal nor a dead end, and makes it the
   * current state (true); false with {@link #result} set when the search ends (goal, limit, exhausted).
   */
  private boolean fetchNext() {
    while (true) {
      int id = states.take(this::nextList);
      if (id < 0) {
        result = states.ended();
        return false;
      }
      double h = heuristic.evaluate(states.state, states.values);
      space.evaluated();
      if (h == Evaluator.INFINITE) {
        continue;
      }
      if (h < best) {
        best = h;
        preferredPriority -= BOOST;
      }
      current = id;
      currentH = h;
      return true;
    }
  }

  /** The open list whose turn it is (the lower priority count, ties to all), null when both are empty. */
  private BucketOpenList nextList() {
    if (preferred.isEmpty() && all.isEmpty()) {
      return null;
    }
    if (preferred.isEmpty() || (!all.isEmpty() && allPriority <= preferredPriority)) {
      allPriority++;
      return all;
    }
    preferredPriority++;
    return preferred;
  }

}
