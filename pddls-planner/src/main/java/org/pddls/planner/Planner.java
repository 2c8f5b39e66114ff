package org.pddls.planner;

import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;

/**
 * Finds a plan for a plain PDDL problem (resolve a PDDLS problem first). Implementations: the
 * embedded planner ({@link EmbeddedPlanner}) and the adapters in {@code org.pddls.planner.external}.
 * A planner that finds no plan returns {@link PlanningResult.NoPlan} with the reason; it throws only
 * for input it cannot plan at all ({@link UnsupportedFeatureException}) or when the planner itself
 * fails ({@link PlanningException}).
 */
public interface Planner {

  /** A short name for reports: {@code embedded}, {@code fast-downward}, ... */
  String name();

  PlanningResult plan(Domain domain, Problem problem);
}
