package org.pddls.planner.internal.search;

import java.util.Arrays;

/**
 * The delete relaxation of a compiled task, built once per search and shared by every relaxed
 * evaluator ({@link AdditiveHeuristic}, {@link MaxHeuristic}, {@link FfHeuristic}). Each relaxed
 * operator is one action's unconditional adds or one conditional effect's adds, whose preconditions are
 * the action's positive precondition facts together with the effect's positive condition facts;
 * negative and numeric conditions count as true (optimistic). Operators without adds are left out:
 * they reach nothing.
 *
 * <p>All in compressed rows: operator {@code o}'s preconditions are {@code pre[preStart[o] ..
 * preStart[o + 1])}, its adds {@code add[addStart[o] .. addStart[o + 1])}, and the operators that need
 * fact {@code f} are {@code needOps[needStart[f] .. needStart[f + 1])}. Immutable after construction.
 */
final class RelaxedTask {

  final CompiledTask task;
  final int operatorCount;
  /** The action each operator relaxes. */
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
    IntList actions = new IntList();
    IntList preStarts = new IntList();
    IntList pres = new IntList();
    IntList addStarts = new IntList();
    IntList adds = new IntList();
    for (int a = 0; a < task.actionCount; a++) {
      if (task.add[a].length > 0) {
        actions.add(a);
        preStarts.add(pres.size());
        pres.addAll(task.prePositive[a]);
        addStarts.add(adds.size());
        adds.addAll(task.add[a]);
      }
      for (CompiledTask.WhenEffect effect : task.whenEffects[a]) {
        if (effect.add().length > 0) {
          actions.add(a);
          preStarts.add(pres.size());
          pres.addAll(union(task.prePositive[a], effect.conditionPositive()));
          addStarts.add(adds.size());
          adds.addAll(effect.add());
        }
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
    int[] needCount = new int[task.factCount + 1];
    for (int o = 0; o < operatorCount; o++) {
      if (preStart[o] == preStart[o + 1]) {
        zero.add(o);
      }
      for (int i = preStart[o]; i < preStart[o + 1]; i++) {
        needCount[pre[i] + 1]++;
      }
    }
    withoutPreconditions = zero.toArray();
    for (int f = 0; f < task.factCount; f++) {
      needCount[f + 1] += needCount[f];
    }
    needStart = needCount.clone();
    needOps = new int[needStart[task.factCount]];
    for (int o = 0; o < operatorCount; o++) {
      for (int i = preStart[o]; i < preStart[o + 1]; i++) {
        needOps[needCount[pre[i]]++] = o;
      }
    }
    goal = task.goalPositive;
    goalFact = new boolean[task.factCount];
    for (int g : goal) {
      goalFact[g] = true;
    }
    preconditionCount = new int[operatorCount];
    for (int o = 0; o < operatorCount; o++) {
      preconditionCount[o] = preStart[o + 1] - preStart[o];
    }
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
