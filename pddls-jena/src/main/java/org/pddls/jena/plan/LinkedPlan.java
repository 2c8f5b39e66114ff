package org.pddls.jena.plan;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanStep;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.context.SymbolKind;

/**
 * A plan whose action and argument names carry their IRIs: what the paper's robot executes ("a sequence
 * of action skills with actual object arguments", each skill and object identified by IRI).
 *
 * <p>Names are looked up in the given {@link LinkedNames} in order (the problem's, seen with its
 * domain, first; then the other domains' when several were merged); an argument is an object or a
 * constant.
 */
public record LinkedPlan(Plan plan, List<LinkedStep> steps) {

  public LinkedPlan {
    Objects.requireNonNull(plan, "plan");
    steps = List.copyOf(steps);
  }

  public static LinkedPlan of(Plan plan, List<LinkedNames> names) {
    List<LinkedStep> steps = new ArrayList<>();
    for (PlanStep step : plan.steps()) {
      List<Optional<String>> arguments = new ArrayList<>();
      for (String argument : step.arguments()) {
        arguments.add(lookup(names, SymbolKind.OBJECT, argument)
            .or(() -> lookup(names, SymbolKind.CONSTANT, argument)));
      }
      steps.add(new LinkedStep(step, lookup(names, SymbolKind.ACTION, step.action()), arguments));
    }
    return new LinkedPlan(plan, steps);
  }

  /** The plan without IRIs (plain PDDL input, or a caller that has no context). */
  public static LinkedPlan unlinked(Plan plan) {
    return of(plan, List.of());
  }

  private static Optional<String> lookup(List<LinkedNames> names, SymbolKind kind, String name) {
    for (LinkedNames n : names) {
      Optional<String> iri = n.iriOf(kind, name);
      if (iri.isPresent()) {
        return iri;
      }
    }
    return Optional.empty();
  }
}
