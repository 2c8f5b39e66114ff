package org.pddls.planner.internal.provider;

import java.util.Set;
import org.pddls.planner.Planner;
import org.pddls.planner.PlannerOption;
import org.pddls.planner.PlannerProvider;
import org.pddls.planner.PlannerRequest;
import org.pddls.planner.UnsupportedFeatureException;
import org.pddls.planner.external.CommandPlanner;

/** Any planner given as a command template. */
public final class CommandProvider implements PlannerProvider {

  @Override
  public String name() {
    return CommandPlanner.DEFAULT_NAME;
  }

  @Override
  public Set<PlannerOption> options() {
    return Set.of(PlannerOption.COMMAND);
  }

  @Override
  public String refusalHint(UnsupportedFeatureException refusal) {
    return EmbeddedProvider.OTHER_PLANNERS;
  }

  /** @throws IllegalArgumentException without a template, or with one that does not parse */
  @Override
  public Planner create(PlannerRequest request) {
    String template = request.command()
        .orElseThrow(() -> new IllegalArgumentException("the command planner needs a command template"));
    return CommandPlanner.builder(template).timeout(request.timeout()).build();
  }
}
