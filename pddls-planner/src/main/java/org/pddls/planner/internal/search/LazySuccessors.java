package org.pddls.planner.internal.search;

import java.util.function.Supplier;
import org.pddls.planner.PlanningResult.NoPlanReason;

/**
 * The state buffers of a lazy search and the step every lazy search shares: a queued (parent, action) entry
 * made into a registered state of its own. A lazy search queues successors unevaluated and turns an entry
 * into a state only when it takes the entry out, so greedy and lama-first do this the same way.
 */
final class LazySuccessors {

  private final SearchSpace space;
  private final CompiledTask task;
  private final StateRegistry registry;
  /** Whether a state reached again on a cheaper path is taken again (weighted A*'s reopening). */
  private final boolean reopen;
  /** The current state; after {@link #successor} the successor's. */
  long[] state;
  double[] values;
  private long[] next;
  private double[] nextValues;
  private int initialId = -1;
  /** The parent of the state {@link #take} last returned. */
  private int lastParent;
  /** Why the search ended, once {@link #take} returned -1. */
  private SearchResult ended;

  LazySuccessors(SearchSpace space) {
    this(space, false);
  }

  LazySuccessors(SearchSpace space, boolean reopen) {
    this.space = space;
    this.reopen = reopen;
    this.task = space.task;
    this.registry = space.registry;
    state = space.newState();
    values = space.newValues();
    next = space.newState();
    nextValues = space.newValues();
  }

  /** Loads the initial state into {@link #state} and registers it; its id. */
  int initial() {
    System.arraycopy(task.initialWords, 0, state, 0, state.length);
    System.arraycopy(task.initialValues, 0, values, 0, values.length);
    initialId = registry.insert(state, values);
    return initialId;
  }

  /** The parent state an entry names. */
  static int parent(long entry) {
    return (int) (entry >>> 32);
  }

  /**
   * Applies the entry's action to its parent's state: the new state's id, now in {@link #state}, with its
   * parent and g recorded; -1 when the action does not apply there or the state was registered before
   * ({@link #state} then holds the parent's) — unless reopening, and this path to it is cheaper: then it
   * gets the new parent and g, and its id is returned as a new state's.
   */
  int successor(long entry) {
    int parent = parent(entry);
    int action = (int) entry;
    registry.load(parent, state, values);
    if (!space.transition.apply(action, state, values, next, nextValues)) {
      return -1;
    }
    int id = registry.insert(next, nextValues);
    double g = registry.g(parent) + task.cost(action, values);
    if (id < 0) {
      id = -id - 1;
      // The initial state has no parent to replace; no path costs less than nothing.
      if (!reopen || id == initialId || !(g < registry.g(id))) {
        return -1;
      }
    }
    registry.setParent(id, parent, action, g);
    long[] swap = state;
    state = next;
    next = swap;
    double[] swapValues = values;
    values = nextValues;
    nextValues = swapValues;
    return id;
  }

  /**
   * Takes entries from the open list {@code lists} gives next (null once all are empty) until one yields a
   * new state that is not a goal: its id, the state in {@link #state}, its parent in {@link #lastParent()}.
   * -1 when the search ends first (a limit, the lists exhausted, or a goal reached), with {@link #ended()}
   * saying how.
   */
  int take(Supplier<BucketOpenList> lists) {
    while (true) {
      NoPlanReason limit = space.limitReached();
      if (limit != null) {
        ended = space.limit(limit);
        return -1;
      }
      BucketOpenList from = lists.get();
      if (from == null) {
        ended = space.exhausted();
        return -1;
      }
      long entry = from.pop();
      int id = successor(entry);
      if (id < 0) {
        continue;
      }
      if (task.isGoal(state, values)) {
        ended = space.found(id);
        return -1;
      }
      lastParent = parent(entry);
      return id;
    }
  }

  int lastParent() {
    return lastParent;
  }

  SearchResult ended() {
    return ended;
  }
}
