package org.pddls.core.check.internal;

import org.pddls.core.model.AndEffect;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Delete;
import org.pddls.core.model.Effect;
import org.pddls.core.model.FluentUpdate;
import org.pddls.core.model.ForallEffect;
import org.pddls.core.model.FunctionDeclaration;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.Term;
import org.pddls.core.model.TimedEffect;
import org.pddls.core.model.WhenEffect;

/** Checks action effects: the atoms they add and delete, and the fluents they update. */
final class EffectChecker {

  /** The one function {@code :action-costs} allows to be increased without numeric fluents. */
  private static final String TOTAL_COST = "total-cost";

  private final Pass pass;
  private final TermChecker terms;
  private final FormulaChecker formulas;
  private final DeclarationChecker declarations;

  EffectChecker(Pass pass, TermChecker terms, FormulaChecker formulas, DeclarationChecker declarations) {
    this.pass = pass;
    this.terms = terms;
    this.formulas = formulas;
    this.declarations = declarations;
  }

  void check(Effect e, Scope scope) {
    if (e instanceof Atom a) {
      terms.atom(a, scope);
    } else if (e instanceof Delete d) {
      terms.atom(d.atom(), scope);
    } else if (e instanceof AndEffect a) {
      a.effects().forEach(x -> check(x, scope));
    } else if (e instanceof ForallEffect f) {
      pass.require(f.span(), "forall in an effect", Requirements.CONDITIONAL_EFFECTS);
      declarations.typedList(f.variables(), "variable");
      scope.push(f.variables());
      check(f.effect(), scope);
      scope.pop();
    } else if (e instanceof WhenEffect w) {
      pass.require(w.span(), "when", Requirements.CONDITIONAL_EFFECTS);
      formulas.check(w.condition(), scope);
      check(w.effect(), scope);
    } else if (e instanceof FluentUpdate u) {
      update(u, scope);
    } else if (e instanceof TimedEffect t) {
      check(t.effect(), scope);
    }
  }

  private void update(FluentUpdate u, Scope scope) {
    terms.functionTerm(u.target(), scope);
    FunctionDeclaration target = pass.symbols.function(u.target().function());
    if (target != null && !target.isNumeric()) {
      pass.require(u.span(), "object fluent " + target.name(), Requirements.OBJECT_FLUENTS);
      if (u.value() instanceof Term t) {
        terms.objectTerm(t, scope);
      }
      return;
    }
    boolean actionCost =
        u.operator().equalsIgnoreCase("increase")
            && PddlNames.key(u.target().function()).equals(TOTAL_COST)
            && pass.requirements.has(Requirements.ACTION_COSTS);
    if (!actionCost) {
      pass.require(u.span(), u.operator() + " of a numeric fluent", Requirements.NUMERIC_FLUENTS);
    }
    terms.numeric(u.value(), scope);
  }
}
