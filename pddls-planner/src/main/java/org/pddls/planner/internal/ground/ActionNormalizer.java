package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.model.Action;
import org.pddls.core.model.AndEffect;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Delete;
import org.pddls.core.model.DerivedPredicate;
import org.pddls.core.model.Effect;
import org.pddls.core.model.FluentUpdate;
import org.pddls.core.model.ForallEffect;
import org.pddls.core.model.Term;
import org.pddls.core.model.TimedEffect;
import org.pddls.core.model.TypedName;
import org.pddls.core.model.Variable;
import org.pddls.core.model.WhenEffect;
import org.pddls.planner.PlanningException;
import org.pddls.planner.internal.task.NumericEffect.Kind;

/**
 * Normalizes one action: precondition to NNF with top-level existentials lifted to parameters, and the
 * effect flattened into {@link EffectSchema}s (one per forall/when context).
 */
final class ActionNormalizer {

  private final Universe universe;
  private final FormulaNormalizer formulas;

  ActionNormalizer(Universe universe) {
    this.universe = universe;
    this.formulas = new FormulaNormalizer(universe);
  }

  ActionSchema normalize(Action action) {
    return normalize(action, false);
  }

  /** A rule {@code (:derived (p ?x) φ)} as the schema of an action with precondition φ that adds (p ?x). */
  ActionSchema normalize(DerivedPredicate rule) {
    List<Term> head = new ArrayList<>();
    for (TypedName parameter : rule.parameters()) {
      head.add(new Variable(parameter.name(), parameter.span()));
    }
    Atom add = new Atom(rule.predicate(), head, rule.span());
    return normalize(new Action(rule.predicate(), rule.parameters(), rule.body(), add, rule.span()), true);
  }

  private ActionSchema normalize(Action action, boolean axiom) {
    Scope scope = new Scope(universe);
    scope.open(action.parameters(), new HashMap<>());
    int printed = scope.size();
    SchemaFormula pre = formulas.normalize(action.precondition(), scope);
    List<Integer> lifted = new ArrayList<>();
    List<SchemaFormula> conjuncts = Conjuncts.of(pre, lifted);
    // Lifted slots were allocated when the quantifier was read, so renumber: parameters, then lifted,
    // then the rest. Renumbering is a permutation of slots applied to every formula of the schema.
    int bound = printed + lifted.size();
    List<EffectSchema> effects = new ArrayList<>();
    if (action.effect() != null) {
      flatten(action.effect(), new int[0], List.of(), scope, effects);
    }
    int[] permutation = permutation(scope.size(), printed, lifted);
    SlotPermutation p = new SlotPermutation(permutation);
    return new ActionSchema(
        action.name(), printed, bound,
        p.apply(scope.slotTypes()), p.apply(scope.slotNames()),
        conjuncts.stream().map(p::apply).toList(),
        effects.stream().map(p::apply).toList(),
        axiom);
  }

  private static int[] permutation(int size, int printed, List<Integer> lifted) {
    int[] map = new int[size];
    java.util.Arrays.fill(map, -1);
    for (int i = 0; i < printed; i++) {
      map[i] = i;
    }
    int next = printed;
    for (int slot : lifted) {
      map[slot] = next++;
    }
    for (int i = 0; i < size; i++) {
      if (map[i] < 0) {
        map[i] = next++;
      }
    }
    return map;
  }

  private void flatten(
      Effect effect, int[] forall, List<SchemaFormula> conditions, Scope scope, List<EffectSchema> out) {
    List<SchemaFormula.Lit> adds = new ArrayList<>();
    List<SchemaFormula.Lit> deletes = new ArrayList<>();
    List<EffectSchema.Update> updates = new ArrayList<>();
    List<Effect> nested = new ArrayList<>();
    collectLeaves(effect, adds, deletes, updates, nested, scope);
    if (!adds.isEmpty() || !deletes.isEmpty() || !updates.isEmpty()) {
      SchemaFormula condition = conditions.isEmpty()
          ? SchemaFormula.TRUE
          : conditions.size() == 1 ? conditions.get(0) : new SchemaFormula.Junction(true, conditions);
      out.add(new EffectSchema(forall, condition, adds, deletes, updates));
    }
    for (Effect e : nested) {
      if (e instanceof ForallEffect f) {
        Map<String, Integer> hidden = new HashMap<>();
        int[] slots = scope.open(f.variables(), hidden);
        int[] all = java.util.Arrays.copyOf(forall, forall.length + slots.length);
        System.arraycopy(slots, 0, all, forall.length, slots.length);
        flatten(f.effect(), all, conditions, scope, out);
        scope.close(hidden);
      } else if (e instanceof WhenEffect w) {
        List<SchemaFormula> more = new ArrayList<>(conditions);
        more.add(formulas.normalize(w.condition(), scope));
        flatten(w.effect(), forall, more, scope, out);
      }
    }
  }

  private void collectLeaves(
      Effect e,
      List<SchemaFormula.Lit> adds,
      List<SchemaFormula.Lit> deletes,
      List<EffectSchema.Update> updates,
      List<Effect> nested,
      Scope scope) {
    if (e instanceof AndEffect a) {
      for (Effect part : a.effects()) {
        collectLeaves(part, adds, deletes, updates, nested, scope);
      }
    } else if (e instanceof Atom a) {
      adds.add(new SchemaFormula.Lit(
          universe.predicate(a.predicate(), a.arguments().size()), formulas.args(a.arguments(), scope), true));
    } else if (e instanceof Delete d) {
      Atom a = d.atom();
      deletes.add(new SchemaFormula.Lit(
          universe.predicate(a.predicate(), a.arguments().size()), formulas.args(a.arguments(), scope), false));
    } else if (e instanceof FluentUpdate u) {
      Kind kind = switch (u.operator()) {
        case "assign" -> Kind.ASSIGN;
        case "increase" -> Kind.INCREASE;
        case "decrease" -> Kind.DECREASE;
        case "scale-up" -> Kind.SCALE_UP;
        case "scale-down" -> Kind.SCALE_DOWN;
        default -> throw new PlanningException("unknown fluent update '" + u.operator() + "'");
      };
      updates.add(new EffectSchema.Update(kind, formulas.fun(u.target(), scope), formulas.expr(u.value(), scope)));
    } else if (e instanceof ForallEffect || e instanceof WhenEffect) {
      nested.add(e);
    } else if (e instanceof TimedEffect) {
      throw Unsupported.durative();
    } else {
      throw new PlanningException("unexpected effect " + e.getClass().getSimpleName());
    }
  }
}
