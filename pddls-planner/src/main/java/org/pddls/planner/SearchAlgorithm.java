package org.pddls.planner;

/** The embedded planner's search. */
public enum SearchAlgorithm {
  /** Greedy best-first search with h_FF, helpful actions and lazy evaluation: fast, plans not optimal. */
  GREEDY,
  /**
   * lama-first's search: lazy greedy best-first with h_FF and the landmark-count heuristic, alternating
   * their open lists and their preferred-operator lists, with boosting.
   */
  LAMA,
  /** Weighted A* with h_FF (weight {@link PlannerSettings#weight()}): better plans, slower. */
  WEIGHTED_ASTAR,
  /** A* with an admissible heuristic: optimal plans (cost), slowest. */
  ASTAR
}
