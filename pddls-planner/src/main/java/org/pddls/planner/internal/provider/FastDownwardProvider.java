package org.pddls.planner.internal.provider;

import java.util.Set;
import org.pddls.planner.Planner;
import org.pddls.planner.PlannerOption;
import org.pddls.planner.PlannerProvider;
import org.pddls.planner.PlannerRequest;
import org.pddls.planner.UnsupportedFeatureException;
import org.pddls.planner.external.FastDownwardPlanner;

/** Fast Downward: lama-first, or seq-opt-lmcut when optimal. */
public final class FastDownwardProvider implements PlannerProvider {

  @Override
  public String name() {
    return FastDownwardPlanner.NAME;
  }

  @Override
  public Set<PlannerOption> options() {
    return Set.of(PlannerOption.PATH);
  }

  /** Fast Downward refuses a feature in some configurations only: seq-opt-lmcut has neither axioms nor conditional effects. */
  @Override
  public String refusalHint(UnsupportedFeatureException refusal) {
    return "plan without --optimal (Fast Downward's lama-first handles more features), or with --planner embedded";
  }

  @Override
  public Planner create(PlannerRequest request) {
    FastDownwardPlanner.Builder builder = FastDownwardPlanner.builder().optimal(request.optimal())
        .timeout(request.timeout());
    request.path().ifPresent(builder::executable);
    return builder.build();
  }
}
