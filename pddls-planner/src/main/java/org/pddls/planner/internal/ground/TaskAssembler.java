package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.BitSet;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.planner.PlanningException;
import org.pddls.planner.internal.task.Condition;
import org.pddls.planner.internal.task.ConditionalEffect;
import org.pddls.planner.internal.task.GroundAction;
import org.pddls.planner.internal.task.GroundAxiom;
import org.pddls.planner.internal.task.GroundTask;
import org.pddls.planner.internal.task.NumericCondition;
import org.pddls.planner.internal.task.NumericEffect;
import org.pddls.planner.internal.task.NumericExpr;

/**
 * Builds the {@link GroundTask} from what the exploration found reachable: facts renumbered in a fixed
 * order (predicate, then arguments), numeric variables nothing changes folded to their initial values,
 * unreachable actions and effects dropped, literals on unreachable facts simplified away, and a goal
 * that is not one conjunction compiled into auxiliary actions that reach a fresh goal fact. Rules of
 * derived predicates become the task's axioms, each in its predicate's layer; derived facts are never
 * part of the initial state (the search derives them).
 */
final class TaskAssembler {

  static final String GOAL_FACT = "(pddls-goal-reached)";
  static final String GOAL_ACTION = "pddls-reach-goal";

  private final Universe universe;
  private final AtomTable atoms;
  private final NumericTable numbers;
  private final double[] initialValues;
  private final GroundExploration exploration;
  private final BitSet initialFacts;
  private final int auxPredicate;
  /** Per predicate, the layer of its axioms; -1 for a predicate that is not derived. */
  private final int[] predicateLayer;
  private final int[] factIndex;
  private final int[] variableIndex;
  private final List<String> facts = new ArrayList<>();
  private final List<String> variables = new ArrayList<>();

  TaskAssembler(Universe universe, AtomTable atoms, boolean[] staticPredicate, int actionBase,
      NumericTable numbers, double[] initialValues, GroundExploration exploration, BitSet initialFacts,
      GroundFormula goal, int auxPredicate, int[] predicateLayer) {
    this.auxPredicate = auxPredicate;
    this.predicateLayer = predicateLayer;
    this.initialFacts = initialFacts;
    this.universe = universe;
    this.atoms = atoms;
    this.numbers = numbers;
    this.initialValues = initialValues;
    this.exploration = exploration;
    BitSet kept = (BitSet) exploration.reachedFacts.clone();
    goalAtoms(goal, kept);
    List<Integer> order = new ArrayList<>();
    for (int id = kept.nextSetBit(0); id >= 0; id = kept.nextSetBit(id + 1)) {
      int p = atoms.atom(id)[0];
      if ((p < actionBase && !staticPredicate[p]) || p == auxPredicate) {
        order.add(id);
      }
    }
    order.sort((a, b) -> Arrays.compare(atoms.atom(a), atoms.atom(b)));
    factIndex = new int[atoms.size()];
    Arrays.fill(factIndex, -1);
    for (int id : order) {
      factIndex[id] = facts.size();
      facts.add(text(atoms.atom(id), true));
    }
    List<Integer> vars = new ArrayList<>();
    for (int v = exploration.modifiedVariables.nextSetBit(0); v >= 0; v = exploration.modifiedVariables.nextSetBit(v + 1)) {
      vars.add(v);
    }
    vars.sort((a, b) -> Arrays.compare(numbers.term(a), numbers.term(b)));
    variableIndex = new int[numbers.size()];
    Arrays.fill(variableIndex, -1);
    for (int v : vars) {
      variableIndex[v] = variables.size();
      variables.add(text(numbers.term(v), false));
    }
  }

  private static void goalAtoms(GroundFormula f, BitSet out) {
    if (f instanceof GroundFormula.Lit l && l.positive()) {
      out.set(l.atom());
    } else if (f instanceof GroundFormula.Junction j) {
      j.parts().forEach(p -> goalAtoms(p, out));
    }
  }

  GroundTask assemble(List<ProtoAction> protos, GroundFormula goal, boolean unitCost) {
    List<GroundAction> actions = new ArrayList<>();
    List<ProtoAction> axiomProtos = new ArrayList<>();
    for (int a = exploration.reachableActions.nextSetBit(0); a >= 0; a = exploration.reachableActions.nextSetBit(a + 1)) {
      atoms.deadline().check();
      ProtoAction p = protos.get(a);
      if (p.axiom()) {
        axiomProtos.add(p);
        continue;
      }
      Condition pre = condition(p.precondition());
      if (pre == null) {
        continue;
      }
      List<ConditionalEffect> effects = new ArrayList<>();
      BitSet firing = exploration.firingEffects.get(a);
      for (int e = firing.nextSetBit(0); e >= 0; e = firing.nextSetBit(e + 1)) {
        ConditionalEffect effect = effect(p.effects().get(e));
        if (effect != null) {
          effects.add(effect);
        }
      }
      effects = withoutNoOps(pre, effects);
      if (effects.isEmpty()) {
        continue;
      }
      actions.add(new GroundAction(p.name(), p.arguments(), pre, effects, expr(p.cost()), p.auxiliary()));
    }
    List<Clause> clauses = Dnf.of(goal, ActionInstantiator.DNF_LIMIT);
    if (clauses == null) {
      throw new PlanningException("the goal has more than " + ActionInstantiator.DNF_LIMIT
          + " disjuncts in disjunctive normal form; try --planner fast-downward");
    }
    List<Condition> goals = new ArrayList<>();
    for (Clause c : clauses) {
      Condition condition = condition(c);
      if (condition != null) {
        goals.add(condition);
      }
    }
    Condition goalCondition;
    if (goals.size() == 1) {
      goalCondition = goals.get(0);
    } else {
      // No clause (the goal is false) or several: a fresh fact that only auxiliary actions add.
      int goalFact = facts.size();
      facts.add(GOAL_FACT);
      NumericExpr cost = new NumericExpr.Constant(unitCost ? 1 : 0);
      ConditionalEffect reach = new ConditionalEffect(Condition.TRUE, new int[] {goalFact}, new int[0], List.of());
      for (Condition g : goals) {
        actions.add(new GroundAction(GOAL_ACTION, List.of(), g, List.of(reach), cost, true));
      }
      goalCondition = new Condition(new int[] {goalFact}, new int[0], List.of());
    }
    BitSet initial = new BitSet();
    for (int id = exploration.reachedFacts.nextSetBit(0); id >= 0; id = exploration.reachedFacts.nextSetBit(id + 1)) {
      if (id < factIndex.length && factIndex[id] >= 0 && initialFact(id) && layer(atoms.atom(id)[0]) < 0) {
        initial.set(factIndex[id]);
      }
    }
    double[] values = new double[variables.size()];
    for (int v = 0; v < variableIndex.length; v++) {
      if (variableIndex[v] >= 0) {
        values[variableIndex[v]] = initialValues[v];
      }
    }
    return new GroundTask(facts, variables, initial, values, actions, goalCondition, unitCost, axioms(axiomProtos));
  }

  private int layer(int predicate) {
    return predicate < predicateLayer.length ? predicateLayer[predicate] : -1;
  }

  /**
   * The axioms sorted by layer. A derived predicate's rules are in its stratum; a compiled disjunction's
   * fact is in the lowest layer that has every literal of its clauses complete (a derived fact it
   * requires in that fact's layer, one it negates in the layer above).
   */
  private List<GroundAxiom> axioms(List<ProtoAction> protos) {
    Map<Integer, Integer> auxLayer = new HashMap<>();
    for (ProtoAction p : protos) {
      int head = p.effects().get(0).add()[0];
      if (atoms.atom(head)[0] == auxPredicate) {
        int at = auxLayer.getOrDefault(head, 0);
        for (int f : p.precondition().positive()) {
          at = Math.max(at, layer(atoms.atom(f)[0]));
        }
        for (int f : p.precondition().negative()) {
          int l = layer(atoms.atom(f)[0]);
          at = Math.max(at, l < 0 ? 0 : l + 1);
        }
        auxLayer.put(head, at);
      }
    }
    List<GroundAxiom> out = new ArrayList<>();
    for (ProtoAction p : protos) {
      int head = p.effects().get(0).add()[0];
      Condition body = condition(p.precondition());
      if (body == null || factIndex[head] < 0 || Arrays.binarySearch(body.positive(), factIndex[head]) >= 0) {
        continue;
      }
      int at = auxLayer.containsKey(head) ? auxLayer.get(head) : layer(atoms.atom(head)[0]);
      out.add(new GroundAxiom(factIndex[head], body, at));
    }
    out.sort(Comparator.comparingInt(GroundAxiom::layer));
    return out;
  }

  private boolean initialFact(int id) {
    return initialFacts.get(id);
  }

  /**
   * Drops what cannot change the state (as Fast Downward's translator does): a delete of a fact the
   * action adds unconditionally (adds win), an add of a fact the precondition requires and no effect
   * deletes. An action left with no effect is a self-loop and is dropped by the caller.
   */
  private static List<ConditionalEffect> withoutNoOps(Condition pre, List<ConditionalEffect> effects) {
    // Small sorted sets, not bit sets: a bit set sized by the largest fact id, three per action, made the
    // work and the garbage grow as actions x facts (gigabytes on large tasks).
    IntList always = new IntList();
    for (ConditionalEffect e : effects) {
      if (e.condition().isTrue()) {
        for (int f : e.add()) {
          always.add(f);
        }
      }
    }
    int[] addedAlwaysSet = sortedSet(always.toArray());
    IntList sometimes = new IntList();
    for (ConditionalEffect e : effects) {
      for (int f : e.delete()) {
        if (java.util.Arrays.binarySearch(addedAlwaysSet, f) < 0) {
          sometimes.add(f);
        }
      }
    }
    int[] deletedSometimesSet = sortedSet(sometimes.toArray());
    int[] requiredSet = sortedSet(pre.positive().clone());
    List<ConditionalEffect> out = new ArrayList<>(effects.size());
    for (ConditionalEffect e : effects) {
      // An add of a fact the action requires and never deletes changes nothing; nor does a delete of a fact
      // it always adds.
      int[] add = dropping(e.add(), requiredSet, deletedSometimesSet);
      int[] delete = dropping(e.delete(), addedAlwaysSet, null);
      if (add.length > 0 || delete.length > 0 || !e.numeric().isEmpty()) {
        out.add(add == e.add() && delete == e.delete() ? e : new ConditionalEffect(e.condition(), add, delete, e.numeric()));
      }
    }
    return out;
  }

  /**
   * {@code facts} without those in the sorted set {@code in} (and not in the sorted set {@code unless}, when
   * given); the same array when none is dropped. Plain loops: this runs for every grounded action.
   */
  private static int[] dropping(int[] facts, int[] in, int[] unless) {
    int kept = 0;
    int[] out = null;
    for (int i = 0; i < facts.length; i++) {
      int f = facts[i];
      boolean drop = java.util.Arrays.binarySearch(in, f) >= 0
          && (unless == null || java.util.Arrays.binarySearch(unless, f) < 0);
      if (drop && out == null) {
        out = java.util.Arrays.copyOf(facts, facts.length);
        kept = i;
      } else if (!drop && out != null) {
        out[kept++] = f;
      }
    }
    return out == null ? facts : java.util.Arrays.copyOf(out, kept);
  }

  /** {@code values} sorted without repeats, in place (the array is the caller's own copy). */
  private static int[] sortedSet(int[] values) {
    java.util.Arrays.sort(values);
    int n = 0;
    for (int i = 0; i < values.length; i++) {
      if (n == 0 || values[i] != values[n - 1]) {
        values[n++] = values[i];
      }
    }
    return n == values.length ? values : java.util.Arrays.copyOf(values, n);
  }

  /** The remapped condition, or null when it can never hold. */
  private Condition condition(Clause c) {
    IntList pos = new IntList();
    for (int f : c.positive()) {
      if (factIndex[f] < 0) {
        return null;
      }
      pos.add(factIndex[f]);
    }
    IntList neg = new IntList();
    for (int f : c.negative()) {
      if (f < factIndex.length && factIndex[f] >= 0) {
        neg.add(factIndex[f]);
      }
    }
    List<NumericCondition> numeric = new ArrayList<>();
    for (NumericCondition n : c.numeric()) {
      NumericCondition r = new NumericCondition(n.comparator(), expr(n.left()), expr(n.right()));
      if (r.left() instanceof NumericExpr.Constant && r.right() instanceof NumericExpr.Constant) {
        if (!r.holds(new double[0])) {
          return null;
        }
      } else {
        numeric.add(r);
      }
    }
    return new Condition(pos.toSortedSet(), neg.toSortedSet(), numeric);
  }

  private ConditionalEffect effect(ProtoAction.Effect e) {
    Condition condition = condition(e.condition());
    if (condition == null) {
      return null;
    }
    IntList add = new IntList();
    for (int f : e.add()) {
      add.add(factIndex[f]);
    }
    IntList delete = new IntList();
    for (int f : e.delete()) {
      if (factIndex[f] >= 0) {
        delete.add(factIndex[f]);
      }
    }
    List<NumericEffect> numeric = new ArrayList<>();
    for (NumericEffect n : e.numeric()) {
      numeric.add(new NumericEffect(n.kind(), variableIndex[n.variable()], expr(n.value())));
    }
    if (add.size() == 0 && delete.size() == 0 && numeric.isEmpty()) {
      return null;
    }
    return new ConditionalEffect(condition, add.toSortedSet(), delete.toSortedSet(), numeric);
  }

  private NumericExpr expr(NumericExpr e) {
    if (e instanceof NumericExpr.Variable v) {
      return variableIndex[v.id()] >= 0
          ? new NumericExpr.Variable(variableIndex[v.id()])
          : new NumericExpr.Constant(initialValues[v.id()]);
    } else if (e instanceof NumericExpr.Binary b) {
      return FormulaInstantiator.fold(new NumericExpr.Binary(b.operator(), expr(b.left()), expr(b.right())));
    }
    return e;
  }

  private String text(int[] tuple, boolean predicate) {
    if (predicate && tuple[0] == auxPredicate) {
      return "(pddls-holds-" + tuple[1] + ")";
    }
    StringBuilder b = new StringBuilder("(");
    b.append(predicate ? universe.predicateName(tuple[0]) : universe.functionName(tuple[0]));
    for (int i = 1; i < tuple.length; i++) {
      b.append(' ').append(universe.objectName(tuple[i]));
    }
    return b.append(')').toString();
  }
}
