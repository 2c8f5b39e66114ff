package org.pddls.planner.validate.internal;

import java.util.ArrayList;
import java.util.List;
import org.pddls.core.model.DerivedPredicate;
import org.pddls.core.model.DerivedStrata;
import org.pddls.core.model.TypedName;
import org.pddls.planner.UnsupportedFeatureException;

/**
 * Derived predicates (axioms): after every state change their atoms are recomputed from scratch as the
 * least fixpoint of their rules, stratum by stratum, so that a rule that negates a derived predicate
 * reads it only once it is complete (the stratified semantics of PDDL 2.2). Domains whose rules are
 * not stratifiable are refused.
 */
final class Derivation {
  private record Fact(int predicate, Tuple arguments) {}

  private final Model model;
  private final Evaluator evaluator;
  private final List<List<DerivedPredicate>> strata;

  Derivation(Model model, Evaluator evaluator) {
    this.model = model;
    this.evaluator = evaluator;
    this.strata = stratify(model);
  }

  boolean isEmpty() {
    return strata.isEmpty();
  }

  void update(State state) {
    for (DerivedPredicate rule : model.derived) {
      state.clear(model.predicates.intern(rule.predicate()));
    }
    for (List<DerivedPredicate> stratum : strata) {
      List<Fact> fresh;
      do {
        fresh = new ArrayList<>();
        for (DerivedPredicate rule : stratum) {
          derive(rule, state, fresh);
        }
        for (Fact fact : fresh) {
          state.add(fact.predicate(), fact.arguments());
        }
      } while (!fresh.isEmpty());
    }
  }

  private void derive(DerivedPredicate rule, State state, List<Fact> fresh) {
    int predicate = model.predicates.intern(rule.predicate());
    List<TypedName> parameters = rule.parameters();
    Bindings bindings = new Bindings();
    Quantification quantification = evaluator.quantification();
    quantification.forEach(parameters, quantification.conjunctGuard(rule.body(), parameters), bindings, () -> {
      int[] ids = new int[parameters.size()];
      for (int i = 0; i < ids.length; i++) {
        ids[i] = bindings.get(parameters.get(i).name());
      }
      Tuple tuple = ids.length == 0 ? Tuple.EMPTY : new Tuple(ids);
      if (!state.holds(predicate, tuple) && evaluator.holds(rule.body(), bindings)) {
        fresh.add(new Fact(predicate, tuple));
      }
      return true;
    });
  }

  /** The rules by stratum, as core's {@link DerivedStrata} says; refuses rules that have none. */
  private static List<List<DerivedPredicate>> stratify(Model model) {
    DerivedStrata strata = DerivedStrata.of(model.derived);
    strata.offender().ifPresent(rule -> {
      throw new UnsupportedFeatureException(":derived-predicates", "the derived predicates are not "
          + "stratified: '" + rule.predicate() + "' depends on its own negation");
    });
    return strata.strata();
  }
}
