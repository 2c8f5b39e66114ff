package org.pddls.planner;

import java.util.Set;

/**
 * A kind of planner a front end can choose by name: what it is called, which request options it
 * takes, what to tell a user when it refuses a feature, and how to make one. The built-in ones are
 * {@code embedded}, {@code fast-downward}, {@code enhsp} and {@code command}; more are found with
 * {@link java.util.ServiceLoader} (see {@link PlannerRegistry}). Implementations are stateless.
 */
public interface PlannerProvider {

  /** The name a user chooses it by, lower case, e.g. {@code fast-downward}. */
  String name();

  /** The options of {@link PlannerRequest} this planner takes; the others must be refused. */
  Set<PlannerOption> options();

  /** What to do when this planner refused a feature of the task (an {@link UnsupportedFeatureException}). */
  String refusalHint(UnsupportedFeatureException refusal);

  /**
   * A planner for the request.
   *
   * @throws IllegalArgumentException when the request's values do not make a planner (a bad template)
   */
  Planner create(PlannerRequest request);
}
