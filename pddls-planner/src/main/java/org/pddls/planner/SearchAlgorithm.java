package org.pddls.planner;

/** The embedded planner's search. */
public enum SearchAlgorithm {
  /** Greedy best-first search with h_FF, helpful actions and lazy evaluation: fast, plans not optimal. */
  GREEDY,
  /** Weighted A* with h_FF (weight {@link PlannerSettings#weight()}): better plans, slower. */
  WEIGHTED_ASTAR,
  /** A* with an admissible heuristic: optimal plans (cost), slowest. */
  ASTAR
}
