/**
 * External planners as {@link org.pddls.planner.Planner}s: {@link
 * org.pddls.planner.external.FastDownwardPlanner}, {@link org.pddls.planner.external.EnhspPlanner} and
 * any command line ({@link org.pddls.planner.external.CommandPlanner}). Each call writes the task as
 * plain PDDL into a fresh temporary directory, runs the planner there as a separate process under a
 * wall-clock limit (killing its whole process tree when it passes), maps the planner's outcome to a
 * {@link org.pddls.planner.PlanningResult} or a {@link org.pddls.planner.PlanningException} carrying
 * the end of its output, gives the plan's names back the domain's spelling, and deletes the directory.
 * A planner that is not installed fails with a {@link org.pddls.planner.PlanningException} saying how
 * to install it or which option or variable to set.
 */
package org.pddls.planner.external;
