package org.pddls.planner.validate;

import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.plan.Plan;
import org.pddls.planner.validate.internal.LiftedPlanValidator;

/**
 * Checks a sequential plan against a domain and problem (plain PDDL: resolve a PDDLS problem first).
 * Thread-safe: a validator holds no state between calls.
 */
public interface PlanValidator {

  static PlanValidator create() {
    return new LiftedPlanValidator();
  }

  /**
   * Replays {@code plan} from the initial state. An invalid plan is a report, not an exception.
   *
   * @throws org.pddls.planner.UnsupportedFeatureException when the domain or problem uses a feature the
   *     validator does not evaluate (durative actions, preferences, constraints, timed initial literals,
   *     object fluents); the exception names the feature
   */
  ValidationReport validate(Domain domain, Problem problem, Plan plan);
}
