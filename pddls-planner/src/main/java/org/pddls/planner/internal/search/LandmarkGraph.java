package org.pddls.planner.internal.search;

import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;
import org.pddls.planner.internal.Deadline;

/**
 * Fact landmarks of a {@link RelaxedTask} with greedy-necessary orderings, found by backchaining from
 * the goal as in RHW's generation (Richter and Westphal 2010), without its disjunctive landmarks and
 * domain transition graphs: for a landmark l not true initially, the operators that can first achieve
 * l are those adding l whose preconditions are relaxed-reachable from the initial state without any
 * operator adding l; every precondition fact they all share must be true before l is first reached,
 * so it is a landmark p, ordered p -> l (greedy-necessary). Goal facts are landmarks. Negated facts
 * ("not p") are facts of the relaxed task and may be landmarks as any other.
 *
 * <p>Landmark {@code i} is relaxed fact {@code fact[i]}; its greedy-necessary successors are
 * {@code child[childStart[i] .. childStart[i + 1])}, the operators adding it {@code achievers[i]}.
 * Immutable after construction.
 */
final class LandmarkGraph {

  final int[] fact;
  final boolean[] goal;
  final int[] childStart;
  final int[] child;
  final int[][] achievers;

  private LandmarkGraph(int[] fact, boolean[] goal, int[][] children, int[][] achievers) {
    this.fact = fact;
    this.goal = goal;
    this.achievers = achievers;
    childStart = new int[fact.length + 1];
    for (int i = 0; i < fact.length; i++) {
      childStart[i + 1] = childStart[i] + children[i].length;
    }
    child = new int[childStart[fact.length]];
    for (int i = 0; i < fact.length; i++) {
      System.arraycopy(children[i], 0, child, childStart[i], children[i].length);
    }
  }

  int size() {
    return fact.length;
  }

  /**
   * Backchains from the goal; when the deadline passes, the landmarks found so far are the graph (each
   * is a landmark, only fewer are found).
   */
  static LandmarkGraph build(RelaxedTask relaxed, long[] initial, Deadline deadline) {
    int[][] addOps = achieversByFact(relaxed);
    Map<Integer, Integer> index = new HashMap<>();
    IntList facts = new IntList();
    java.util.List<IntList> children = new java.util.ArrayList<>();
    for (int g : relaxed.goal) {
      intern(g, index, facts, children);
    }
    boolean[] reached = new boolean[relaxed.factCount];
    int[] unreached = new int[relaxed.operatorCount];
    int[] stack = new int[relaxed.factCount];
    boolean stopped = false;
    for (int next = 0; next < facts.size() && !stopped; next++) {
      int l = facts.get(next);
      if (relaxed.holds(initial, l)) {
        continue;
      }
      stopped = deadline.passed();
      reachWithout(relaxed, initial, l, addOps, reached, unreached, stack);
      int[] shared = null;
      for (int o : addOps[l]) {
        if (!allReached(relaxed, o, reached)) {
          continue;
        }
        int[] row = Arrays.copyOfRange(relaxed.pre, relaxed.preStart[o], relaxed.preStart[o + 1]);
        Arrays.sort(row);
        shared = shared == null ? row : intersect(shared, row);
      }
      if (shared == null) {
        continue; // relaxed-unreachable: the heuristics prove the dead end
      }
      int li = index.get(l);
      for (int p : shared) {
        int pi = intern(p, index, facts, children);
        if (pi != li) {
          children.get(pi).add(li);
        }
      }
    }
    int n = facts.size();
    int[] fact = facts.toArray();
    boolean[] goal = new boolean[n];
    int[][] childRows = new int[n][];
    int[][] achievers = new int[n][];
    for (int i = 0; i < n; i++) {
      goal[i] = relaxed.goalFact[fact[i]];
      childRows[i] = distinct(children.get(i).toArray());
      achievers[i] = addOps[fact[i]];
    }
    return new LandmarkGraph(fact, goal, childRows, achievers);
  }

  private static int intern(int f, Map<Integer, Integer> index, IntList facts, java.util.List<IntList> children) {
    Integer known = index.get(f);
    if (known != null) {
      return known;
    }
    int i = facts.size();
    index.put(f, i);
    facts.add(f);
    children.add(new IntList());
    return i;
  }

  /** Marks in {@code reached} the facts relaxed-reachable from the initial state by operators that do not add {@code l}. */
  private static void reachWithout(RelaxedTask relaxed, long[] initial, int l, int[][] addOps,
      boolean[] reached, int[] unreached, int[] stack) {
    Arrays.fill(reached, false);
    System.arraycopy(relaxed.preconditionCount, 0, unreached, 0, relaxed.operatorCount);
    boolean[] blocked = new boolean[relaxed.operatorCount];
    for (int o : addOps[l]) {
      blocked[o] = true;
    }
    int top = 0;
    for (int f = 0; f < relaxed.factCount; f++) {
      if (relaxed.holds(initial, f)) {
        reached[f] = true;
        stack[top++] = f;
      }
    }
    for (int o : relaxed.withoutPreconditions) {
      top = fire(relaxed, o, blocked, reached, stack, top);
    }
    while (top > 0) {
      int f = stack[--top];
      for (int i = relaxed.needStart[f], end = relaxed.needStart[f + 1]; i < end; i++) {
        int o = relaxed.needOps[i];
        if (--unreached[o] == 0) {
          top = fire(relaxed, o, blocked, reached, stack, top);
        }
      }
    }
  }

  private static int fire(RelaxedTask relaxed, int o, boolean[] blocked, boolean[] reached, int[] stack, int top) {
    if (blocked[o]) {
      return top;
    }
    for (int i = relaxed.addStart[o], end = relaxed.addStart[o + 1]; i < end; i++) {
      int g = relaxed.add[i];
      if (!reached[g]) {
        reached[g] = true;
        stack[top++] = g;
      }
    }
    return top;
  }

  private static boolean allReached(RelaxedTask relaxed, int o, boolean[] reached) {
    for (int i = relaxed.preStart[o], end = relaxed.preStart[o + 1]; i < end; i++) {
      if (!reached[relaxed.pre[i]]) {
        return false;
      }
    }
    return true;
  }

  /** The facts of sorted {@code a} also in sorted {@code b}. */
  private static int[] intersect(int[] a, int[] b) {
    int[] out = new int[a.length];
    int n = 0;
    int i = 0;
    int j = 0;
    while (i < a.length && j < b.length) {
      if (a[i] < b[j]) {
        i++;
      } else if (b[j] < a[i]) {
        j++;
      } else {
        out[n++] = a[i++];
        j++;
      }
    }
    return Arrays.copyOf(out, n);
  }

  static int[][] achieversByFact(RelaxedTask relaxed) {
    int[] count = new int[relaxed.factCount];
    for (int i = 0; i < relaxed.add.length; i++) {
      count[relaxed.add[i]]++;
    }
    int[][] rows = new int[relaxed.factCount][];
    for (int f = 0; f < relaxed.factCount; f++) {
      rows[f] = new int[count[f]];
      count[f] = 0;
    }
    for (int o = 0; o < relaxed.operatorCount; o++) {
      for (int i = relaxed.addStart[o], end = relaxed.addStart[o + 1]; i < end; i++) {
        int f = relaxed.add[i];
        rows[f][count[f]++] = o;
      }
    }
    return rows;
  }

  private static int[] distinct(int[] values) {
    return Arrays.stream(values).distinct().toArray();
  }
}
