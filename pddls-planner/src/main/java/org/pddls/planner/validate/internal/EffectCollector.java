package org.pddls.planner.validate.internal;

import org.pddls.core.model.AndEffect;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Delete;
import org.pddls.core.model.Effect;
import org.pddls.core.model.FluentUpdate;
import org.pddls.core.model.ForallEffect;
import org.pddls.core.model.NumericExpression;
import org.pddls.core.model.WhenEffect;
import org.pddls.planner.UnsupportedFeatureException;

/** Turns a lifted effect, under a binding, into the {@link StepChanges} of one step. */
final class EffectCollector {
  private final Evaluator evaluator;

  EffectCollector(Evaluator evaluator) {
    this.evaluator = evaluator;
  }

  void collect(Effect effect, Bindings bindings, StepChanges changes) {
    if (effect == null) {
      return;
    }
    Model model = evaluator.model();
    if (effect instanceof Atom atom) {
      changes.add(model.predicates.intern(atom.predicate()), evaluator.ground(atom.arguments(), bindings));
    } else if (effect instanceof Delete delete) {
      Atom atom = delete.atom();
      changes.delete(model.predicates.intern(atom.predicate()), evaluator.ground(atom.arguments(), bindings));
    } else if (effect instanceof AndEffect and) {
      for (Effect part : and.effects()) {
        collect(part, bindings, changes);
      }
    } else if (effect instanceof WhenEffect when) {
      if (evaluator.holds(when.condition(), bindings)) {
        collect(when.effect(), bindings, changes);
      }
    } else if (effect instanceof ForallEffect forall) {
      Quantification quantification = evaluator.quantification();
      var guard = forall.effect() instanceof WhenEffect when
          ? quantification.conjunctGuard(when.condition(), forall.variables())
          : null;
      quantification.forEach(forall.variables(), guard, bindings, () -> {
        collect(forall.effect(), bindings, changes);
        return true;
      });
    } else if (effect instanceof FluentUpdate update) {
      if (!(update.value() instanceof NumericExpression value)) {
        throw new UnsupportedFeatureException(":object-fluents",
            "the plan validator does not evaluate object fluents: " + update.target().function());
      }
      changes.update(update.operator(), evaluator.fluent(update.target(), bindings),
          evaluator.value(value, bindings), FormulaText.of(update.target(), model, bindings));
    } else {
      throw new UnsupportedFeatureException(":durative-actions",
          "the plan validator does not apply timed effects");
    }
  }
}
