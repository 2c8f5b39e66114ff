package org.pddls.planner.validate.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.model.And;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Comparison;
import org.pddls.core.model.DerivedPredicate;
import org.pddls.core.model.Formula;
import org.pddls.core.model.Imply;
import org.pddls.core.model.Not;
import org.pddls.core.model.Or;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.Quantified;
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

  /** One occurrence of a predicate in a rule's body, and whether it occurs negated. */
  private record Use(String predicate, boolean positive) {}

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

  /** Groups the rules by stratum: level(p) ≥ level(q) when p uses q, > when p uses q negated. */
  private static List<List<DerivedPredicate>> stratify(Model model) {
    Map<String, Integer> level = new HashMap<>();
    model.derived.forEach(rule -> level.put(PddlNames.key(rule.predicate()), 0));
    int limit = level.size();
    boolean changed = true;
    while (changed) {
      changed = false;
      for (DerivedPredicate rule : model.derived) {
        String head = PddlNames.key(rule.predicate());
        List<Use> uses = new ArrayList<>();
        uses(rule.body(), true, uses);
        for (Use use : uses) {
          Integer used = level.get(use.predicate());
          if (used == null) {
            continue;
          }
          int needed = use.positive() ? used : used + 1;
          if (level.get(head) < needed) {
            if (needed > limit) {
              throw new UnsupportedFeatureException(":derived-predicates", "the derived predicates are not "
                  + "stratified: '" + rule.predicate() + "' depends on its own negation");
            }
            level.put(head, needed);
            changed = true;
          }
        }
      }
    }
    List<List<DerivedPredicate>> strata = new ArrayList<>();
    for (DerivedPredicate rule : model.derived) {
      int at = level.get(PddlNames.key(rule.predicate()));
      while (strata.size() <= at) {
        strata.add(new ArrayList<>());
      }
      strata.get(at).add(rule);
    }
    strata.removeIf(List::isEmpty);
    return strata;
  }

  /** Collects the predicate occurrences of {@code formula} with their polarity. */
  private static void uses(Formula formula, boolean positive, List<Use> out) {
    if (formula instanceof Atom atom) {
      out.add(new Use(PddlNames.key(atom.predicate()), positive));
    } else if (formula instanceof Not not) {
      uses(not.operand(), !positive, out);
    } else if (formula instanceof And and) {
      and.operands().forEach(f -> uses(f, positive, out));
    } else if (formula instanceof Or or) {
      or.operands().forEach(f -> uses(f, positive, out));
    } else if (formula instanceof Imply imply) {
      uses(imply.antecedent(), !positive, out);
      uses(imply.consequent(), positive, out);
    } else if (formula instanceof Quantified quantified) {
      uses(quantified.body(), positive, out);
    } else if (!(formula instanceof Comparison) && formula != null) {
      throw new UnsupportedFeatureException(":derived-predicates",
          "the plan validator does not evaluate " + formula.getClass().getSimpleName() + " in a derived predicate");
    }
  }
}
