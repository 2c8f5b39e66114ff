package org.pddls.planner.validate.internal;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.pddls.core.model.Action;
import org.pddls.core.model.TypedName;
import org.pddls.core.plan.PlanStep;
import org.pddls.planner.validate.FailureKind;
import org.pddls.planner.validate.ValidationFailure;

/**
 * Applies one plan step to the state: the action and its arguments are checked against the domain,
 * the precondition is evaluated, the effects are gathered in the state before and applied. The state
 * changes only when the step succeeds.
 */
final class StepApplication {
  private final Model model;
  private final State state;
  private final Evaluator evaluator;
  private final EffectCollector effects;

  StepApplication(Model model, State state, Evaluator evaluator) {
    this.model = model;
    this.state = state;
    this.evaluator = evaluator;
    this.effects = new EffectCollector(evaluator);
  }

  /** Applies step number {@code number} (1-based); returns its failure, or empty when it applied. */
  Optional<ValidationFailure> apply(int number, PlanStep step) {
    Action action = model.action(step.action());
    if (action == null) {
      return fail(number, step, FailureKind.UNKNOWN_ACTION, List.of(),
          "the domain has no action '" + step.action() + "'");
    }
    List<TypedName> parameters = action.parameters();
    if (parameters.size() != step.arguments().size()) {
      return fail(number, step, FailureKind.WRONG_ARITY, List.of(), "'" + action.name() + "' takes "
          + parameters.size() + " argument" + (parameters.size() == 1 ? "" : "s") + ", the step gives "
          + step.arguments().size());
    }
    Bindings bindings = new Bindings();
    for (int i = 0; i < parameters.size(); i++) {
      String argument = step.arguments().get(i);
      int object = model.objects.find(argument);
      TypedName parameter = parameters.get(i);
      if (object < 0) {
        return fail(number, step, FailureKind.UNKNOWN_OBJECT, List.of(),
            "'" + argument + "' is neither an object of the problem nor a constant of the domain");
      }
      if (!model.types.admits(parameter.type(), object)) {
        return fail(number, step, FailureKind.WRONG_TYPE, List.of(), "'" + argument + "' is not of type "
            + String.join(" or ", TypeTable.describe(parameter.type())) + " (parameter " + parameter.name() + ")");
      }
      bindings.bind(parameter.name(), object);
    }
    try {
      if (!evaluator.holds(action.precondition(), bindings)) {
        List<String> literals = new ArrayList<>();
        List<String> values = new ArrayList<>();
        evaluator.explainFalse(action.precondition(), bindings, literals, values);
        return fail(number, step, FailureKind.PRECONDITION_FALSE, literals, String.join(", ", values));
      }
      StepChanges changes = new StepChanges();
      effects.collect(action.effect(), bindings, changes);
      changes.applyTo(state);
      return Optional.empty();
    } catch (EvaluationException e) {
      return fail(number, step, e.kind(), e.literals(), e.getMessage());
    }
  }

  private static Optional<ValidationFailure> fail(int number, PlanStep step, FailureKind kind,
      List<String> literals, String detail) {
    return Optional.of(new ValidationFailure(kind, number, Optional.of(step), literals, detail));
  }
}
