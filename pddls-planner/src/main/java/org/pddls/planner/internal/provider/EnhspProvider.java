package org.pddls.planner.internal.provider;

import java.util.Set;
import org.pddls.planner.Planner;
import org.pddls.planner.PlannerOption;
import org.pddls.planner.PlannerProvider;
import org.pddls.planner.PlannerRequest;
import org.pddls.planner.UnsupportedFeatureException;
import org.pddls.planner.external.EnhspPlanner;

/** ENHSP, the numeric planner: greedy with h_add, or its admissible search when optimal. */
public final class EnhspProvider implements PlannerProvider {

  @Override
  public String name() {
    return EnhspPlanner.NAME;
  }

  @Override
  public Set<PlannerOption> options() {
    return Set.of(PlannerOption.PATH);
  }

  @Override
  public String refusalHint(UnsupportedFeatureException refusal) {
    return EmbeddedProvider.OTHER_PLANNERS;
  }

  @Override
  public Planner create(PlannerRequest request) {
    EnhspPlanner.Builder builder = EnhspPlanner.builder().optimal(request.optimal()).timeout(request.timeout());
    request.path().ifPresent(builder::jar);
    return builder.build();
  }
}
