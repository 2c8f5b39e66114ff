package org.pddls.planner.internal.search;

import org.pddls.planner.PlanningResult;

/** What the search answered: the actions of a plan (indexes into the task's actions, auxiliary ones included) or why there is none. */
public sealed interface SearchResult {

  long expanded();

  long evaluated();

  long generated();

  record Found(int[] actions, double cost, long expanded, long evaluated, long generated)
      implements SearchResult {
    public Found {
      actions = actions.clone();
    }

    @Override
    public int[] actions() {
      return actions.clone();
    }
  }

  record Failed(PlanningResult.NoPlanReason reason, String explanation, long expanded, long evaluated,
      long generated) implements SearchResult {}
}
