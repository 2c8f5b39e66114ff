package org.pddls.planner;

import java.util.List;
import java.util.Objects;
import org.pddls.core.plan.Plan;

/** What a planner answered: a plan, or why there is none. */
public sealed interface PlanningResult {

  PlanningStatistics statistics();

  /** A plan was found (and, for the embedded planner, validated). */
  record Solved(Plan plan, PlanningStatistics statistics) implements PlanningResult {
    public Solved {
      Objects.requireNonNull(plan, "plan");
      Objects.requireNonNull(statistics, "statistics");
    }
  }

  /**
   * No plan. {@code unreachableGoals} names the goal literals that no sequence of actions can reach
   * (relaxed reachability proves it) when the reason is {@link NoPlanReason#UNSOLVABLE} and they are
   * known; {@code explanation} says the rest in one sentence.
   */
  record NoPlan(NoPlanReason reason, String explanation, List<String> unreachableGoals,
      PlanningStatistics statistics) implements PlanningResult {
    public NoPlan {
      Objects.requireNonNull(reason, "reason");
      Objects.requireNonNull(explanation, "explanation");
      unreachableGoals = List.copyOf(unreachableGoals);
      Objects.requireNonNull(statistics, "statistics");
    }
  }

  enum NoPlanReason {
    /** Proved: no plan exists (relaxed reachability or an exhausted complete search). */
    UNSOLVABLE,
    /** The time limit passed first. */
    TIME_LIMIT,
    /** The memory (or state) limit was reached first. */
    MEMORY_LIMIT,
    /** An incomplete search gave up without proving anything. */
    INCOMPLETE
  }
}
