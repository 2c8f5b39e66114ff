package org.pddls.planner;

/**
 * The choices of a {@link PlannerRequest} that only some planners take; a {@link PlannerProvider} says
 * which of them its planner accepts, so that a front end can refuse the others by name.
 */
public enum PlannerOption {
  /** {@link PlannerRequest#path()}: where the planner's program is installed. */
  PATH,
  /** {@link PlannerRequest#command()}: the command line template of an arbitrary planner. */
  COMMAND,
  /** {@link PlannerRequest#search()} and {@link PlannerRequest#weight()}: the embedded search. */
  SEARCH
}
