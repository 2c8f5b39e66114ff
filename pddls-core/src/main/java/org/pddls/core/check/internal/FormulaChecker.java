package org.pddls.core.check.internal;

import org.pddls.core.model.And;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Comparison;
import org.pddls.core.model.Formula;
import org.pddls.core.model.Imply;
import org.pddls.core.model.Modal;
import org.pddls.core.model.Not;
import org.pddls.core.model.Or;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.Preference;
import org.pddls.core.model.Quantified;
import org.pddls.core.model.Quantifier;
import org.pddls.core.model.Term;
import org.pddls.core.model.Timed;

/**
 * Checks goal descriptions (preconditions, goals, conditions, constraints, bodies of derived predicates):
 * the symbols they use and the requirements their connectives need.
 */
final class FormulaChecker {

  private final Pass pass;
  private final TermChecker terms;
  private final DeclarationChecker declarations;

  FormulaChecker(Pass pass, TermChecker terms, DeclarationChecker declarations) {
    this.pass = pass;
    this.terms = terms;
    this.declarations = declarations;
  }

  void check(Formula formula, Scope scope) {
    check(formula, scope, false);
  }

  /** A {@code :duration} constraint: comparisons on {@code ?duration} need no numeric fluents. */
  void checkDuration(Formula formula, Scope scope) {
    check(formula, scope, true);
  }

  private void check(Formula f, Scope scope, boolean duration) {
    if (f instanceof Atom a) {
      terms.atom(a, scope);
    } else if (f instanceof Not n) {
      // (not (= ?x ?y)) is how :equality domains say "different"; it needs no negative preconditions.
      if (!isEquality(n.operand())) {
        pass.require(n.span(), "not in a condition", Requirements.NEGATIVE_PRECONDITIONS);
      }
      check(n.operand(), scope, duration);
    } else if (f instanceof And a) {
      a.operands().forEach(o -> check(o, scope, duration));
    } else if (f instanceof Or o) {
      pass.require(o.span(), "or", Requirements.DISJUNCTIVE_PRECONDITIONS);
      o.operands().forEach(x -> check(x, scope, duration));
    } else if (f instanceof Imply i) {
      pass.require(i.span(), "imply", Requirements.DISJUNCTIVE_PRECONDITIONS);
      check(i.antecedent(), scope, duration);
      check(i.consequent(), scope, duration);
    } else if (f instanceof Quantified q) {
      if (q.quantifier() == Quantifier.EXISTS) {
        pass.require(q.span(), "exists", Requirements.EXISTENTIAL_PRECONDITIONS);
      } else {
        pass.require(q.span(), "forall", Requirements.UNIVERSAL_PRECONDITIONS);
      }
      declarations.typedList(q.variables(), "variable");
      scope.push(q.variables());
      check(q.body(), scope, duration);
      scope.pop();
    } else if (f instanceof Comparison c) {
      comparison(c, scope, duration);
    } else if (f instanceof Preference p) {
      pass.require(p.span(), "preference", Requirements.PREFERENCES);
      if (p.name() != null) {
        pass.preferences.add(PddlNames.key(p.name()));
      }
      check(p.body(), scope, duration);
    } else if (f instanceof Timed t) {
      check(t.body(), scope, duration);
    } else if (f instanceof Modal m) {
      pass.require(m.span(), m.operator(), Requirements.CONSTRAINTS);
      m.operands().forEach(o -> check(o, scope, duration));
    }
  }

  private void comparison(Comparison c, Scope scope, boolean duration) {
    if (c.operator().equals("=") && !terms.isNumeric(c.left()) && !terms.isNumeric(c.right())) {
      pass.require(c.span(), "=", Requirements.EQUALITY);
      objectSide(c.left(), scope);
      objectSide(c.right(), scope);
      return;
    }
    if (!duration) {
      pass.require(
          c.span(),
          "numeric comparison " + c.operator(),
          Requirements.NUMERIC_FLUENTS);
    }
    terms.numeric(c.left(), scope);
    terms.numeric(c.right(), scope);
  }

  /** {@code undefined} is the one non-term value an object comparison can have. */
  private void objectSide(org.pddls.core.model.Expression e, Scope scope) {
    if (e instanceof Term t) {
      terms.objectTerm(t, scope);
    }
  }

  private boolean isEquality(Formula f) {
    return f instanceof Comparison c
        && c.operator().equals("=")
        && !terms.isNumeric(c.left())
        && !terms.isNumeric(c.right());
  }

  /** Collects preference names without checking, for metrics that name preferences of the domain. */
  static void collectPreferences(Formula f, java.util.Set<String> into) {
    if (f instanceof Preference p) {
      if (p.name() != null) {
        into.add(PddlNames.key(p.name()));
      }
      collectPreferences(p.body(), into);
    } else if (f instanceof Not n) {
      collectPreferences(n.operand(), into);
    } else if (f instanceof And a) {
      a.operands().forEach(o -> collectPreferences(o, into));
    } else if (f instanceof Or o) {
      o.operands().forEach(x -> collectPreferences(x, into));
    } else if (f instanceof Imply i) {
      collectPreferences(i.antecedent(), into);
      collectPreferences(i.consequent(), into);
    } else if (f instanceof Quantified q) {
      collectPreferences(q.body(), into);
    } else if (f instanceof Timed t) {
      collectPreferences(t.body(), into);
    } else if (f instanceof Modal m) {
      m.operands().forEach(o -> collectPreferences(o, into));
    }
  }
}
