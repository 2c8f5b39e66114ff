package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.BitSet;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.planner.PlanningException;
import org.pddls.planner.internal.task.NumericCondition;
import org.pddls.planner.internal.task.NumericEffect;
import org.pddls.planner.internal.task.NumericExpr;

/**
 * Compiles a precondition whose DNF would blow up: each disjunctive conjunct becomes an auxiliary fact
 * that auxiliary actions ({@code pddls-derive}, cost 0) add when one of its clauses holds. To stay sound
 * without axioms, every action effect that could falsify the disjunction (deleting a fact it needs,
 * adding a fact it forbids, changing a variable it reads) deletes the auxiliary fact, so the fact holds
 * only while the disjunction does. Identical disjunctions share one fact.
 */
final class DisjunctionCompiler {

  static final String DERIVE_ACTION = "pddls-derive";

  private final AtomTable atoms;
  private final int predicate;
  private final Map<GroundFormula, Integer> ids = new HashMap<>();
  private final List<Integer> auxAtoms = new ArrayList<>();
  private final Map<Integer, IntList> byDeletedFact = new HashMap<>();
  private final Map<Integer, IntList> byAddedFact = new HashMap<>();
  private final Map<Integer, IntList> byVariable = new HashMap<>();
  private final List<ProtoAction> derivations = new ArrayList<>();

  DisjunctionCompiler(AtomTable atoms, int predicate) {
    this.atoms = atoms;
    this.predicate = predicate;
  }

  int predicate() {
    return predicate;
  }

  boolean used() {
    return !auxAtoms.isEmpty();
  }

  List<ProtoAction> derivations() {
    return derivations;
  }

  /** The precondition as one clause over literal conjuncts and auxiliary facts. */
  Clause compile(GroundFormula pre, int limit, String what) {
    List<GroundFormula> parts = pre instanceof GroundFormula.Junction j && j.conjunction() ? j.parts() : List.of(pre);
    Clause clause = Clause.TRUE;
    for (GroundFormula part : parts) {
      List<Clause> options = Dnf.of(part, limit);
      if (options == null) {
        throw new PlanningException("a disjunction in the precondition of " + what + " has more than " + limit
            + " disjuncts in disjunctive normal form (try --planner fast-downward)");
      }
      if (options.isEmpty()) {
        return null;
      }
      Clause next = options.size() == 1 ? options.get(0) : auxiliary(part, options);
      clause = clause.and(next);
      if (clause == null) {
        return null;
      }
    }
    return clause;
  }

  private Clause auxiliary(GroundFormula part, List<Clause> options) {
    Integer k = ids.get(part);
    if (k == null) {
      k = auxAtoms.size();
      ids.put(part, k);
      int atom = atoms.intern(new int[] {predicate, k});
      auxAtoms.add(atom);
      ProtoAction.Effect add = new ProtoAction.Effect(Clause.TRUE, new int[] {atom}, new int[0], List.of());
      for (Clause c : options) {
        derivations.add(new ProtoAction(DERIVE_ACTION, List.of(), c, List.of(add), new NumericExpr.Constant(0), true));
        for (int f : c.positive()) {
          byDeletedFact.computeIfAbsent(f, x -> new IntList()).add(k);
        }
        for (int f : c.negative()) {
          byAddedFact.computeIfAbsent(f, x -> new IntList()).add(k);
        }
        for (NumericCondition n : c.numeric()) {
          BitSet vars = new BitSet();
          GroundExploration.variables(n.left(), vars);
          GroundExploration.variables(n.right(), vars);
          final int kk = k;
          vars.stream().forEach(v -> byVariable.computeIfAbsent(v, x -> new IntList()).add(kk));
        }
      }
    }
    return new Clause(new int[] {auxAtoms.get(k)}, new int[0], List.of());
  }

  /** The actions with every effect that may falsify an auxiliary fact's disjunction also deleting it. */
  List<ProtoAction> invalidating(List<ProtoAction> actions) {
    if (!used()) {
      return actions;
    }
    List<ProtoAction> out = new ArrayList<>(actions.size());
    for (ProtoAction a : actions) {
      List<ProtoAction.Effect> effects = new ArrayList<>();
      for (ProtoAction.Effect e : a.effects()) {
        IntList extra = new IntList();
        for (int f : e.delete()) {
          addAll(byDeletedFact.get(f), extra);
        }
        for (int f : e.add()) {
          addAll(byAddedFact.get(f), extra);
        }
        for (NumericEffect n : e.numeric()) {
          addAll(byVariable.get(n.variable()), extra);
        }
        if (extra.size() == 0) {
          effects.add(e);
        } else {
          IntList delete = new IntList();
          for (int f : e.delete()) {
            delete.add(f);
          }
          for (int k : extra.toSortedSet()) {
            delete.add(auxAtoms.get(k));
          }
          effects.add(new ProtoAction.Effect(e.condition(), e.add(), delete.toSortedSet(), e.numeric()));
        }
      }
      out.add(new ProtoAction(a.name(), a.arguments(), a.precondition(), effects, a.cost(), a.auxiliary()));
    }
    return out;
  }

  private static void addAll(IntList from, IntList to) {
    if (from != null) {
      for (int i = 0; i < from.size(); i++) {
        to.add(from.get(i));
      }
    }
  }
}
