package org.pddls.planner.validate.internal;

import org.pddls.core.model.Atom;
import org.pddls.core.model.FluentAssignment;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.NumericExpression;
import org.pddls.core.model.Problem;
import org.pddls.core.model.TimedLiteral;
import org.pddls.planner.PlanningException;
import org.pddls.planner.UnsupportedFeatureException;

/** The state a problem's {@code :init} describes (closed world: negative literals only restate it). */
final class InitialState {
  private InitialState() {}

  static void load(Problem problem, Evaluator evaluator, State state) {
    Model model = evaluator.model();
    if (model.declaresFunction(Model.TOTAL_COST)) {
      // The IPC convention VAL and Fast Downward follow: (total-cost) starts at 0 unless :init says otherwise.
      state.set(new State.FluentKey(model.functions.intern(Model.TOTAL_COST), Tuple.EMPTY), 0);
    }
    Bindings none = new Bindings();
    for (InitElement element : problem.init()) {
      if (element instanceof Atom atom) {
        state.add(model.predicates.intern(atom.predicate()), evaluator.ground(atom.arguments(), none));
      } else if (element instanceof FluentAssignment assignment) {
        if (!(assignment.value() instanceof NumericExpression value)) {
          throw new UnsupportedFeatureException(":object-fluents",
              "the plan validator does not evaluate object fluents: " + assignment.function().function());
        }
        try {
          state.set(evaluator.fluent(assignment.function(), none), evaluator.value(value, none));
        } catch (EvaluationException e) {
          throw new PlanningException("the initial value of " + assignment.function().function()
              + " cannot be computed: " + e.getMessage());
        }
      } else if (element instanceof TimedLiteral) {
        throw new UnsupportedFeatureException(":timed-initial-literals",
            "the plan validator validates sequential plans only; timed initial literals need a temporal validator");
      }
    }
  }
}
