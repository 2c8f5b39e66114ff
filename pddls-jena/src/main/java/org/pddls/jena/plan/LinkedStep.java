package org.pddls.jena.plan;

import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.pddls.core.plan.PlanStep;

/**
 * A plan step with the IRIs its names stand for: the action's (a skill a robot runs by IRI) and each
 * argument's (the objects it acts on). A name the context does not bind has no IRI (empty).
 */
public record LinkedStep(PlanStep step, Optional<String> actionIri, List<Optional<String>> argumentIris) {

  public LinkedStep {
    Objects.requireNonNull(step, "step");
    Objects.requireNonNull(actionIri, "actionIri");
    argumentIris = List.copyOf(argumentIris);
    if (argumentIris.size() != step.arguments().size()) {
      throw new IllegalArgumentException("one IRI slot per argument of " + step);
    }
  }
}
