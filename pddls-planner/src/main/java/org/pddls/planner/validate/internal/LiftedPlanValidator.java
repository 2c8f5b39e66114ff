package org.pddls.planner.validate.internal;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.OptionalDouble;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.plan.Plan;
import org.pddls.planner.validate.FailureKind;
import org.pddls.planner.validate.PlanValidator;
import org.pddls.planner.validate.ValidationFailure;
import org.pddls.planner.validate.ValidationReport;

/** Replays a plan on the lifted model, step by step, and stops at the first failure. */
public final class LiftedPlanValidator implements PlanValidator {

  @Override
  public ValidationReport validate(Domain domain, Problem problem, Plan plan) {
    Objects.requireNonNull(domain, "domain");
    Objects.requireNonNull(problem, "problem");
    Objects.requireNonNull(plan, "plan");
    Model model = new Model(domain, problem);
    State state = new State();
    Evaluator evaluator = new Evaluator(model, state);
    Derivation derivation = new Derivation(model, evaluator);
    InitialState.load(problem, evaluator, state);
    derivation.update(state);
    StepApplication application = new StepApplication(model, state, evaluator);
    for (int i = 0; i < plan.steps().size(); i++) {
      Optional<ValidationFailure> failure = application.apply(i + 1, plan.steps().get(i));
      if (failure.isPresent()) {
        return new ValidationReport(failure, i, cost(model, state, i), OptionalDouble.empty());
      }
      evaluator.steps(i + 1);
      if (!derivation.isEmpty()) {
        derivation.update(state);
      }
    }
    int applied = plan.steps().size();
    Optional<ValidationFailure> goal = goalFailure(problem, evaluator);
    OptionalDouble metric = goal.isEmpty() ? metric(problem, evaluator) : OptionalDouble.empty();
    return new ValidationReport(goal, applied, cost(model, state, applied), metric);
  }

  private static Optional<ValidationFailure> goalFailure(Problem problem, Evaluator evaluator) {
    Bindings none = new Bindings();
    try {
      if (evaluator.holds(problem.goal(), none)) {
        return Optional.empty();
      }
      List<String> literals = new ArrayList<>();
      List<String> values = new ArrayList<>();
      evaluator.explainFalse(problem.goal(), none, literals, values);
      return Optional.of(new ValidationFailure(FailureKind.GOAL_NOT_SATISFIED, 0, Optional.empty(), literals,
          String.join(", ", values)));
    } catch (EvaluationException e) {
      return Optional.of(new ValidationFailure(e.kind(), 0, Optional.empty(), e.literals(),
          "in the goal: " + e.getMessage()));
    }
  }

  /** The final {@code (total-cost)} when the domain declares it, else one per applied step. */
  private static double cost(Model model, State state, int applied) {
    if (!model.declaresFunction(Model.TOTAL_COST)) {
      return applied;
    }
    Double value = state.value(new State.FluentKey(model.functions.intern(Model.TOTAL_COST), Tuple.EMPTY));
    return value == null ? 0 : value;
  }

  private static OptionalDouble metric(Problem problem, Evaluator evaluator) {
    if (problem.metric() == null || problem.metric().expression() == null) {
      return OptionalDouble.empty();
    }
    try {
      return OptionalDouble.of(evaluator.value(problem.metric().expression(), new Bindings()));
    } catch (EvaluationException e) {
      // A metric over a fluent the plan never set has no value; the plan is still valid.
      return OptionalDouble.empty();
    }
  }
}
