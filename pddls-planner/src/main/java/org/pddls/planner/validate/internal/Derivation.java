package org.pddls.planner.validate.internal;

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
      // A stratum's rules are monotone in its own atoms: adding each atom as soon as it is derived
      // reaches the same least fixpoint in fewer rounds than adding a round's atoms at its end.
      boolean grew;
      do {
        grew = false;
        for (DerivedPredicate rule : stratum) {
          grew |= derive(rule, state);
        }
      } while (grew);
    }
  }

  /** Adds the atoms the rule derives that do not hold yet; true when there was one. */
  private boolean derive(DerivedPredicate rule, State state) {
    int predicate = model.predicates.intern(rule.predicate());
    List<TypedName> parameters = rule.parameters();
    Bindings bindings = new Bindings();
    Quantification quantification = evaluator.quantification();
    boolean[] added = {false};
    quantification.forEach(parameters, quantification.conjunctGuard(rule.body(), parameters), bindings, () -> {
      int[] ids = new int[parameters.size()];
      for (int i = 0; i < ids.length; i++) {
        ids[i] = bindings.get(parameters.get(i).name());
      }
      Tuple tuple = ids.length == 0 ? Tuple.EMPTY : new Tuple(ids);
      if (!state.holds(predicate, tuple) && evaluator.holds(rule.body(), bindings)) {
        state.add(predicate, tuple);
        added[0] = true;
      }
      return true;
    });
    return added[0];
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
