package org.pddls.core.check.internal;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.model.Action;
import org.pddls.core.model.DerivedPredicate;
import org.pddls.core.model.DurativeAction;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.Structure;

/** Checks actions, durative actions and derived predicates, each in the scope of its parameters. */
final class StructureChecker {

  private final Pass pass;
  private final DeclarationChecker declarations;
  private final TermChecker terms;
  private final FormulaChecker formulas;
  private final EffectChecker effects;

  StructureChecker(Pass pass) {
    this.pass = pass;
    this.declarations = new DeclarationChecker(pass);
    this.terms = new TermChecker(pass);
    this.formulas = new FormulaChecker(pass, terms, declarations);
    this.effects = new EffectChecker(pass, terms, formulas, declarations);
  }

  DeclarationChecker declarations() {
    return declarations;
  }

  TermChecker terms() {
    return terms;
  }

  FormulaChecker formulas() {
    return formulas;
  }

  void structures(List<Structure> structures) {
    // Several :derived rules for one predicate are normal; actions of one name are not.
    Map<String, SourceSpan> actionNames = new HashMap<>();
    for (Structure s : structures) {
      if (s instanceof Action a) {
        declarations.duplicate(actionNames, a.name(), a.span(), "action");
        action(a);
      } else if (s instanceof DurativeAction d) {
        declarations.duplicate(actionNames, d.name(), d.span(), "action");
        durative(d);
      } else {
        derived((DerivedPredicate) s);
      }
    }
  }

  private void action(Action a) {
    Scope scope = parameters(a.parameters());
    if (a.precondition() != null) {
      formulas.check(a.precondition(), scope);
    }
    if (a.effect() != null) {
      effects.check(a.effect(), scope);
    }
  }

  private void durative(DurativeAction d) {
    pass.require(d.span(), "durative action " + d.name(), Requirements.DURATIVE_ACTIONS);
    Scope scope = parameters(d.parameters());
    if (d.duration() != null) {
      formulas.checkDuration(d.duration(), scope);
    }
    if (d.condition() != null) {
      formulas.check(d.condition(), scope);
    }
    if (d.effect() != null) {
      effects.check(d.effect(), scope);
    }
  }

  private void derived(DerivedPredicate d) {
    pass.require(d.span(), "derived predicate " + d.predicate(), Requirements.DERIVED_PREDICATES);
    Symbols.Signature signature = pass.symbols.predicate(d.predicate());
    if (signature == null) {
      pass.report.error(
          d.span(),
          "undeclared-predicate",
          "derived predicate " + d.predicate() + " is not declared",
          "declare it in :predicates");
    } else if (signature.arity() != d.parameters().size()) {
      pass.report.error(
          d.span(),
          "arity-mismatch",
          "predicate " + d.predicate() + " takes " + signature.arity() + " arguments, the rule has "
              + d.parameters().size(),
          "check the declaration of " + d.predicate());
    }
    Scope scope = parameters(d.parameters());
    formulas.check(d.body(), scope);
  }

  private Scope parameters(List<org.pddls.core.model.TypedName> parameters) {
    declarations.typedList(parameters, "parameter");
    Scope scope = Scope.empty();
    scope.push(parameters);
    return scope;
  }
}
