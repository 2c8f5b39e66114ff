package org.pddls.planner.validate.internal;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import org.pddls.core.model.And;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Formula;
import org.pddls.core.model.Imply;
import org.pddls.core.model.Not;
import org.pddls.core.model.Or;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.Quantified;
import org.pddls.core.model.Term;
import org.pddls.core.model.TypedName;
import org.pddls.core.model.Variable;

/**
 * Enumerates the bindings of quantified variables. Naively a variable ranges over every object of its
 * type, which costs |objects|^k per evaluation; when the body can only matter where a positive atom
 * holds — a conjunct of {@code exists}, the antecedent of {@code forall ... (imply ...)}, a negated
 * disjunct of {@code forall ... (or (not ...) ...)}, the condition of {@code forall ... (when ...)} —
 * the variables that atom mentions range over the facts of its predicate instead (the "guard"). Every
 * other binding makes the body false (exists) or vacuously true (forall), so the answer is the same.
 */
final class Quantification {
  /** Receives each binding; returns false to stop the enumeration. */
  interface Visitor {
    boolean visit();
  }

  private final Model model;
  private final State state;
  private final Evaluator evaluator;

  Quantification(Model model, State state, Evaluator evaluator) {
    this.model = model;
    this.state = state;
    this.evaluator = evaluator;
  }

  boolean exists(Quantified quantified, Bindings bindings) {
    boolean[] found = {false};
    forEach(quantified.variables(), conjunctGuard(quantified.body(), quantified.variables()), bindings, () -> {
      found[0] = evaluator.holds(quantified.body(), bindings);
      return !found[0];
    });
    return found[0];
  }

  boolean forall(Quantified quantified, Bindings bindings) {
    Formula body = quantified.body();
    Atom guard = null;
    if (body instanceof Imply imply) {
      guard = conjunctGuard(imply.antecedent(), quantified.variables());
    } else if (body instanceof Or or) {
      for (Formula operand : or.operands()) {
        if (operand instanceof Not not && not.operand() instanceof Atom atom
            && mentions(atom, quantified.variables())) {
          guard = atom;
          break;
        }
      }
    }
    return forEach(quantified.variables(), guard, bindings, () -> evaluator.holds(body, bindings));
  }

  /** A positive atom among the top-level conjuncts of {@code formula} that mentions one of the variables. */
  Atom conjunctGuard(Formula formula, List<TypedName> variables) {
    if (formula instanceof Atom atom) {
      return mentions(atom, variables) ? atom : null;
    }
    if (formula instanceof And and) {
      for (Formula operand : and.operands()) {
        if (operand instanceof Atom atom && mentions(atom, variables)) {
          return atom;
        }
      }
    }
    return null;
  }

  private static boolean mentions(Atom atom, List<TypedName> variables) {
    for (Term argument : atom.arguments()) {
      if (argument instanceof Variable variable && indexOf(variables, variable.name()) >= 0) {
        return true;
      }
    }
    return false;
  }

  private static int indexOf(List<TypedName> variables, String name) {
    for (int i = 0; i < variables.size(); i++) {
      if (PddlNames.same(variables.get(i).name(), name)) {
        return i;
      }
    }
    return -1;
  }

  /**
   * Binds {@code variables} in turn and calls {@code visitor} for each binding, restricted by
   * {@code guard} when not null. Returns false when the visitor stopped the enumeration.
   */
  boolean forEach(List<TypedName> variables, Atom guard, Bindings bindings, Visitor visitor) {
    if (guard == null) {
      return bindRest(variables, 0, new boolean[variables.size()], bindings, visitor);
    }
    int size = guard.arguments().size();
    int[] slot = new int[size];
    for (int i = 0; i < size; i++) {
      Term argument = guard.arguments().get(i);
      slot[i] = argument instanceof Variable variable ? indexOf(variables, variable.name()) : -1;
    }
    int predicate = model.predicates.intern(guard.predicate());
    Set<Tuple> facts = state.facts(predicate);
    for (int i = 0; i < size; i++) {
      if (slot[i] < 0) {
        // An argument already known: only the facts with that object there can match.
        Set<Tuple> bucket = state.facts(predicate, i, evaluator.term(guard.arguments().get(i), bindings));
        if (bucket.size() < facts.size()) {
          facts = bucket;
        }
      }
    }
    // Snapshot: effects and derivations never change the state while bindings are enumerated, but a
    // copy keeps that an invariant of this class rather than of its callers.
    List<Tuple> candidates = new ArrayList<>(facts);
    for (Tuple fact : candidates) {
      if (fact.size() != size) {
        continue;
      }
      int[] assigned = new int[variables.size()];
      java.util.Arrays.fill(assigned, -1);
      boolean matches = true;
      for (int i = 0; i < size && matches; i++) {
        int value = fact.get(i);
        if (slot[i] >= 0) {
          if (assigned[slot[i]] < 0) {
            assigned[slot[i]] = value;
          } else {
            matches = assigned[slot[i]] == value;
          }
        } else {
          matches = evaluator.term(guard.arguments().get(i), bindings) == value;
        }
      }
      boolean[] fixed = new boolean[variables.size()];
      for (int v = 0; v < variables.size() && matches; v++) {
        if (assigned[v] >= 0) {
          matches = model.types.admits(variables.get(v).type(), assigned[v]);
          fixed[v] = true;
        }
      }
      if (!matches) {
        continue;
      }
      Integer[] previous = new Integer[variables.size()];
      for (int v = 0; v < variables.size(); v++) {
        if (fixed[v]) {
          previous[v] = bindings.bind(variables.get(v).name(), assigned[v]);
        }
      }
      boolean go = bindRest(variables, 0, fixed, bindings, visitor);
      for (int v = variables.size() - 1; v >= 0; v--) {
        if (fixed[v]) {
          bindings.restore(variables.get(v).name(), previous[v]);
        }
      }
      if (!go) {
        return false;
      }
    }
    return true;
  }

  private boolean bindRest(List<TypedName> variables, int index, boolean[] fixed, Bindings bindings,
      Visitor visitor) {
    if (index == variables.size()) {
      return visitor.visit();
    }
    if (fixed[index]) {
      return bindRest(variables, index + 1, fixed, bindings, visitor);
    }
    TypedName variable = variables.get(index);
    for (int object : model.types.objectsOf(variable.type())) {
      Integer previous = bindings.bind(variable.name(), object);
      boolean go = bindRest(variables, index + 1, fixed, bindings, visitor);
      bindings.restore(variable.name(), previous);
      if (!go) {
        return false;
      }
    }
    return true;
  }
}
