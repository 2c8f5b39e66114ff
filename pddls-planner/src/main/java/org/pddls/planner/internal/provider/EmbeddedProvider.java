package org.pddls.planner.internal.provider;

import java.util.Set;
import org.pddls.planner.EmbeddedPlanner;
import org.pddls.planner.Planner;
import org.pddls.planner.PlannerOption;
import org.pddls.planner.PlannerProvider;
import org.pddls.planner.PlannerRequest;
import org.pddls.planner.PlannerSettings;
import org.pddls.planner.SearchAlgorithm;
import org.pddls.planner.UnsupportedFeatureException;

/** The embedded planner: nothing to install; its search is chosen by the request. */
public final class EmbeddedProvider implements PlannerProvider {

  /** The way out for what the embedded planner refuses, used by planners that have no better one. */
  static final String OTHER_PLANNERS =
      "use --planner fast-downward (derived predicates) or --planner enhsp (numeric, temporal)";

  @Override
  public String name() {
    return "embedded";
  }

  @Override
  public Set<PlannerOption> options() {
    return Set.of(PlannerOption.SEARCH);
  }

  @Override
  public String refusalHint(UnsupportedFeatureException refusal) {
    return OTHER_PLANNERS;
  }

  @Override
  public Planner create(PlannerRequest request) {
    SearchAlgorithm search = request.search()
        .orElse(request.optimal() ? SearchAlgorithm.ASTAR : PlannerSettings.DEFAULT_SEARCH);
    return EmbeddedPlanner.create(PlannerSettings.builder().search(search).weight(request.weight())
        .timeout(request.timeout()).maxStates(request.maxStates()).maxMemory(request.maxMemory())
        .anytime(request.anytime()).betterPlans(request.betterPlans()).cancelled(request.cancelled()).build());
  }
}
