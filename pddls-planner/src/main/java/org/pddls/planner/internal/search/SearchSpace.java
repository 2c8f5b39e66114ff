package org.pddls.planner.internal.search;

import org.pddls.planner.PlanningResult.NoPlanReason;
import org.pddls.planner.internal.Deadline;

/**
 * What every search algorithm shares: the compiled task, the state registry, successor generation,
 * the limits and the counters reported with the result.
 */
final class SearchSpace {

  /**
   * How many limit checks pass between two looks at the clock (System.nanoTime is not free); an
   * evaluation, which on large tasks takes far longer than a clock reading, makes the next check look.
   */
  private static final int CLOCK_INTERVAL = 256;

  final CompiledTask task;
  final StateRegistry registry;
  final SuccessorGenerator generator;
  final Transition transition;
  private final Deadline deadline;
  private final long maxStates;
  private final MemoryBudget memory;
  /** Whether the memory budget, not the state count, was the limit reached. */
  private boolean memoryExceeded;
  private int untilClock = CLOCK_INTERVAL;

  long expanded;
  long evaluated;
  long generated;

  SearchSpace(CompiledTask task, Deadline deadline, long maxStates, long maxMemory) {
    this.task = task;
    this.registry = new StateRegistry(task.words, task.numericCount);
    this.generator = new SuccessorGenerator(task);
    this.transition = new Transition(task);
    this.deadline = deadline;
    this.maxStates = maxStates;
    this.memory = new MemoryBudget(maxMemory);
  }

  long[] newState() {
    return new long[task.words];
  }

  double[] newValues() {
    return new double[task.numericCount];
  }

  /** The limit that is reached, or null; the clock is read only every few hundred calls. */
  NoPlanReason limitReached() {
    if (registry.size() > maxStates) {
      return NoPlanReason.MEMORY_LIMIT;
    }
    if (--untilClock <= 0) {
      untilClock = CLOCK_INTERVAL;
      if (deadline.passed()) {
        return NoPlanReason.TIME_LIMIT;
      }
      if (memory.exceeded()) {
        memoryExceeded = true;
        return NoPlanReason.MEMORY_LIMIT;
      }
    }
    return null;
  }

  /** Counts an evaluation; the next {@link #limitReached} reads the clock. */
  void evaluated() {
    evaluated++;
    untilClock = 1;
  }

  SearchResult.Found found(int goalState) {
    return new SearchResult.Found(registry.path(goalState), registry.g(goalState), expanded, evaluated,
        generated);
  }

  SearchResult.Failed failed(NoPlanReason reason, String explanation) {
    return new SearchResult.Failed(reason, explanation, expanded, evaluated, generated);
  }

  SearchResult.Failed limit(NoPlanReason reason) {
    if (reason == NoPlanReason.MEMORY_LIMIT && memoryExceeded) {
      return failed(reason, "the search filled its memory budget (" + (memory.bytes() >> 20) + " MB of heap) with "
          + registry.size() + " states without reaching the goal");
    }
    return failed(reason, reason == NoPlanReason.MEMORY_LIMIT
        ? "the search stored " + registry.size() + " states, more than the limit, without reaching the goal"
        : "the time limit passed after " + expanded + " expansions without reaching the goal");
  }

  SearchResult.Failed initialDeadEnd() {
    return failed(NoPlanReason.UNSOLVABLE,
        "no sequence of actions reaches the goal, even ignoring delete effects and numeric conditions");
  }

  SearchResult.Failed exhausted() {
    return failed(NoPlanReason.UNSOLVABLE, "the search explored all " + registry.size()
        + " reachable states (proved dead ends pruned) and none satisfies the goal");
  }
}
