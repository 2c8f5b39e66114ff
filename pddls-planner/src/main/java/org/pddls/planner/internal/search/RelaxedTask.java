package org.pddls.planner.internal.search;

import java.util.Arrays;
import java.util.List;
import org.pddls.planner.internal.task.GroundAxiom;

/**
 * The delete relaxation of a compiled task, built once per search and shared by every relaxed
 * evaluator ({@link AdditiveHeuristic}, {@link MaxHeuristic}, {@link FfHeuristic}). Each relaxed
 * operator is one action's unconditional adds or one conditional effect's adds, whose preconditions are
 * the action's precondition facts together with the effect's condition facts, as Fast Downward's
 * translation makes them. A negative condition {@code (not p)} is a fact of its own, "not p", as the
 * translator's negated atoms: true in a state where p is false, reached by the operators that delete
 * p; it exists only for the atoms some condition or goal negates, which is where it matters. Numeric
 * conditions count as true (optimistic). Operators that reach nothing are left out. Axioms are
 * operators of cost 0 without an action ({@link #AXIOM}), as in Fast Downward: one per axiom reaching
 * its head, and for a negated derived fact "not d" the rules of {@link NegatedAxioms}.
 *
 * <p>All in compressed rows: operator {@code o}'s preconditions are {@code pre[preStart[o] ..
 * preStart[o + 1])}, its adds {@code add[addStart[o] .. addStart[o + 1])}, and the operators that need
 * fact {@code f} are {@code needOps[needStart[f] .. needStart[f + 1])}. Immutable after construction.
 */
final class RelaxedTask {

  final CompiledTask task;
  /** The task's facts, then the negated ones: relaxed fact {@code task.factCount + k} is "not negated[k]". */
  final int factCount;
  final int[] negated;
  /** Per task fact, its negated relaxed fact, or -1 when no condition negates it. */
  private final int[] negation;
  final int operatorCount;
  /** The action of an axiom's operator: it has none, costs 0 and is never a preferred operator. */
  static final int AXIOM = -1;
  /** The action each operator relaxes, or {@link #AXIOM}. */
  final int[] action;
  final int[] preStart;
  final int[] pre;
  final int[] addStart;
  final int[] add;
  /** Operators with no precondition fact: they fire in every exploration. */
  final int[] withoutPreconditions;
  final int[] needStart;
  final int[] needOps;
  /** The positive goal facts (negative and numeric goals are relaxed away). */
  final int[] goal;
  final boolean[] goalFact;
  /** Per operator, how many precondition facts it has: the start value of its counter. */
  final int[] preconditionCount;

  RelaxedTask(CompiledTask task) {
    this.task = task;
    negation = new int[task.factCount];
    java.util.Arrays.fill(negation, -1);
    IntList negatedFacts = new IntList();
    for (int a = 0; a < task.actionCount; a++) {
      negate(task.preNegative[a], negatedFacts);
      for (CompiledTask.WhenEffect effect : task.whenEffects[a]) {
        negate(effect.conditionNegative(), negatedFacts);
      }
    }
    negate(task.goalNegative, negatedFacts);
    List<GroundAxiom> axioms = task.task.axioms();
    for (GroundAxiom axiom : axioms) {
      negate(axiom.condition().negative(), negatedFacts);
    }
    // A negated derived fact is reached by rules of its own, which may negate further facts.
    NegatedAxioms negatedAxioms = new NegatedAxioms(axioms, task.factCount);
    for (int i = 0; i < negatedFacts.size(); i++) {
      negate(negatedAxioms.negatedIn(negatedFacts.get(i)), negatedFacts);
    }
    negated = negatedFacts.toArray();
    factCount = task.factCount + negated.length;
    IntList actions = new IntList();
    IntList preStarts = new IntList();
    IntList pres = new IntList();
    IntList addStarts = new IntList();
    IntList adds = new IntList();
    for (int a = 0; a < task.actionCount; a++) {
      int[] pre = facts(task.prePositive[a], task.preNegative[a]);
      int[] reached = reached(task.add[a], task.delete[a]);
      if (reached.length > 0) {
        actions.add(a);
        preStarts.add(pres.size());
        pres.addAll(pre);
        addStarts.add(adds.size());
        adds.addAll(reached);
      }
      for (CompiledTask.WhenEffect effect : task.whenEffects[a]) {
        int[] effectReached = reached(effect.add(), effect.delete());
        if (effectReached.length > 0) {
          actions.add(a);
          preStarts.add(pres.size());
          pres.addAll(union(pre, facts(effect.conditionPositive(), effect.conditionNegative())));
          addStarts.add(adds.size());
          adds.addAll(effectReached);
        }
      }
    }
    for (GroundAxiom axiom : axioms) {
      addOperator(AXIOM, facts(axiom.condition().positive(), axiom.condition().negative()),
          new int[] {axiom.head()}, actions, preStarts, pres, addStarts, adds);
    }
    for (int k = 0; k < negated.length; k++) {
      for (NegatedAxioms.Clause c : negatedAxioms.clauses(negated[k])) {
        addOperator(AXIOM, facts(c.positive(), c.negative()), new int[] {task.factCount + k},
            actions, preStarts, pres, addStarts, adds);
      }
    }
    operatorCount = actions.size();
    preStarts.add(pres.size());
    addStarts.add(adds.size());
    action = actions.toArray();
    preStart = preStarts.toArray();
    pre = pres.toArray();
    addStart = addStarts.toArray();
    add = adds.toArray();

    IntList zero = new IntList();
    int[] needCount = new int[factCount + 1];
    for (int o = 0; o < operatorCount; o++) {
      if (preStart[o] == preStart[o + 1]) {
        zero.add(o);
      }
      for (int i = preStart[o]; i < preStart[o + 1]; i++) {
        needCount[pre[i] + 1]++;
      }
    }
    withoutPreconditions = zero.toArray();
    for (int f = 0; f < factCount; f++) {
      needCount[f + 1] += needCount[f];
    }
    needStart = needCount.clone();
    needOps = new int[needStart[factCount]];
    for (int o = 0; o < operatorCount; o++) {
      for (int i = preStart[o]; i < preStart[o + 1]; i++) {
        needOps[needCount[pre[i]]++] = o;
      }
    }
    goal = facts(task.goalPositive, task.goalNegative);
    goalFact = new boolean[factCount];
    for (int g : goal) {
      goalFact[g] = true;
    }
    preconditionCount = new int[operatorCount];
    for (int o = 0; o < operatorCount; o++) {
      preconditionCount[o] = preStart[o + 1] - preStart[o];
    }
  }


  private static void addOperator(int action, int[] pre, int[] add, IntList actions, IntList preStarts,
      IntList pres, IntList addStarts, IntList adds) {
    actions.add(action);
    preStarts.add(pres.size());
    pres.addAll(pre);
    addStarts.add(adds.size());
    adds.addAll(add);
  }

  /** Whether relaxed fact {@code f} holds in the state: a task fact that is true, or a negated one that is false. */
  boolean holds(long[] state, int f) {
    return f < task.factCount ? CompiledTask.has(state, f) : !CompiledTask.has(state, negated[f - task.factCount]);
  }

  private void negate(int[] facts, IntList negatedFacts) {
    for (int f : facts) {
      if (negation[f] < 0) {
        negation[f] = task.factCount + negatedFacts.size();
        negatedFacts.add(f);
      }
    }
  }

  /** The positive facts and the negated facts of the negative ones, sorted. */
  private int[] facts(int[] positive, int[] negative) {
    if (negative.length == 0) {
      return positive;
    }
    int[] negatedOnes = new int[negative.length];
    for (int i = 0; i < negative.length; i++) {
      negatedOnes[i] = negation[negative[i]];
    }
    Arrays.sort(negatedOnes);
    return union(positive, negatedOnes);
  }

  /** What an effect reaches: its adds, and "not p" for each deleted p that some condition negates. */
  private int[] reached(int[] add, int[] delete) {
    IntList negatedOnes = new IntList();
    for (int f : delete) {
      if (negation[f] >= 0) {
        negatedOnes.add(negation[f]);
      }
    }
    if (negatedOnes.size() == 0) {
      return add;
    }
    int[] sorted = negatedOnes.toArray();
    Arrays.sort(sorted);
    return union(add, sorted);
  }

  private static int[] union(int[] a, int[] b) {
    // Both sorted: merge without duplicates.
    int[] out = new int[a.length + b.length];
    int i = 0;
    int j = 0;
    int n = 0;
    while (i < a.length || j < b.length) {
      int next;
      if (j >= b.length || (i < a.length && a[i] < b[j])) {
        next = a[i++];
      } else if (i >= a.length || b[j] < a[i]) {
        next = b[j++];
      } else {
        next = a[i++];
        j++;
      }
      if (n == 0 || out[n - 1] != next) {
        out[n++] = next;
      }
    }
    return Arrays.copyOf(out, n);
  }
}
