package org.pddls.planner.internal.search;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.planner.internal.Deadline;

/**
 * Fact and disjunctive landmarks of a {@link RelaxedTask} with greedy-necessary orderings, found by
 * backchaining from the goal as in RHW's generation (Richter and Westphal 2010), without its domain
 * transition graphs: for a landmark l not true initially, the operators that can first achieve l are
 * those adding a fact of l whose preconditions are relaxed-reachable from the initial state without
 * any operator adding one; every precondition fact they all share must be true before l is first
 * reached, so it is a landmark p, ordered p -> l (greedy-necessary). Where every first achiever needs
 * some fact of one predicate (and no shared one), the set of those facts is a disjunctive landmark,
 * kept as RHW keeps it: 2 to 4 facts, none true initially, none a fact landmark, not overlapping another
 * disjunctive landmark but an identical one; a fact landmark found later drops the disjunctive landmarks
 * it overlaps. Goal facts are landmarks. Negated facts ("not p") may be fact landmarks, never part of a
 * disjunctive one.
 *
 * <p>Landmark {@code i} holds when one of {@code facts[i]} does; {@code fact[i]} is its fact when it
 * has one, -1 when it is disjunctive. Its greedy-necessary successors are
 * {@code child[childStart[i] .. childStart[i + 1])}, the operators adding one of its facts
 * {@code achievers[i]}. Immutable after construction.
 */
final class LandmarkGraph {

  /** RHW's bound: disjunctive landmarks of more facts than this say too little. */
  private static final int MAX_DISJUNCTION = 4;

  final int[][] facts;
  final int[] fact;
  final boolean[] goal;
  final int[] childStart;
  final int[] child;
  final int[][] achievers;

  private LandmarkGraph(int[][] facts, boolean[] goal, int[][] children, int[][] achievers) {
    this.facts = facts;
    this.goal = goal;
    this.achievers = achievers;
    fact = new int[facts.length];
    for (int i = 0; i < facts.length; i++) {
      fact[i] = facts[i].length == 1 ? facts[i][0] : -1;
    }
    childStart = new int[facts.length + 1];
    for (int i = 0; i < facts.length; i++) {
      childStart[i + 1] = childStart[i] + children[i].length;
    }
    child = new int[childStart[facts.length]];
    for (int i = 0; i < facts.length; i++) {
      System.arraycopy(children[i], 0, child, childStart[i], children[i].length);
    }
  }

  int size() {
    return facts.length;
  }

  /** Whether landmark {@code i} holds in the state: one of its facts does. */
  boolean holds(RelaxedTask relaxed, long[] state, int i) {
    for (int f : facts[i]) {
      if (relaxed.holds(state, f)) {
        return true;
      }
    }
    return false;
  }

  /**
   * Backchains from the goal; when the deadline passes, the landmarks found so far are the graph (each
   * is a landmark, only fewer are found).
   */
  static LandmarkGraph build(RelaxedTask relaxed, long[] initial, Deadline deadline) {
    return new Builder(relaxed, initial).run(deadline);
  }

  /** The generation's working state: landmarks in the order found, each processed once. */
  private static final class Builder {
    private final RelaxedTask relaxed;
    private final long[] initial;
    private final int[][] addOps;
    /** Per relaxed fact, its predicate's number, -1 for a negated fact (never in a disjunction). */
    private final int[] predicate;
    private final List<int[]> landmarks = new ArrayList<>();
    private final List<IntList> children = new ArrayList<>();
    private final List<Boolean> dropped = new ArrayList<>();
    /** Fact landmarks by fact. */
    private final Map<Integer, Integer> simple = new HashMap<>();
    /** Per relaxed fact, the live disjunctive landmark it is part of, -1 when none. */
    private final int[] disjunctionOf;
    private final boolean[] reached;
    private final int[] unreached;
    private final int[] stack;
    private final boolean[] blocked;
    /** Per relaxed fact, the exploration that needs it (a precondition of an achiever of its landmark). */
    private final int[] neededIn;
    private int exploration;
    /** Needed facts the current exploration has not reached yet: at 0 it has what backchaining reads. */
    private int missing;

    Builder(RelaxedTask relaxed, long[] initial) {
      this.relaxed = relaxed;
      this.initial = initial;
      addOps = achieversByFact(relaxed);
      predicate = predicates(relaxed);
      disjunctionOf = new int[relaxed.factCount];
      Arrays.fill(disjunctionOf, -1);
      reached = new boolean[relaxed.factCount];
      unreached = new int[relaxed.operatorCount];
      stack = new int[relaxed.factCount];
      blocked = new boolean[relaxed.operatorCount];
      neededIn = new int[relaxed.factCount];
    }

    LandmarkGraph run(Deadline deadline) {
      for (int g : relaxed.goal) {
        addSimple(g);
      }
      for (int next = 0; next < landmarks.size() && !deadline.passed(); next++) {
        if (!dropped.get(next) && !holdsInitially(landmarks.get(next))) {
          backchain(next);
        }
      }
      return assemble();
    }

    private void backchain(int l) {
      int[] lFacts = landmarks.get(l);
      reachWithout(lFacts);
      List<int[]> firstAchievers = new ArrayList<>();
      int[] shared = null;
      for (int f : lFacts) {
        for (int o : addOps[f]) {
          if (!allReached(o)) {
            continue;
          }
          int[] row = Arrays.copyOfRange(relaxed.pre, relaxed.preStart[o], relaxed.preStart[o + 1]);
          Arrays.sort(row);
          firstAchievers.add(row);
          shared = shared == null ? row : intersect(shared, row);
        }
      }
      if (shared == null) {
        return; // relaxed-unreachable: the heuristics prove the dead end
      }
      for (int p : shared) {
        int pi = addSimple(p);
        if (pi != l && !dropped.get(pi)) {
          children.get(pi).add(l);
        }
      }
      for (int[] disjunction : disjunctions(firstAchievers)) {
        int di = addDisjunctive(disjunction);
        if (di >= 0 && di != l) {
          children.get(di).add(l);
        }
      }
    }

    /**
     * Per predicate that every first achiever needs a fact of (a fact that is no fact landmark), the
     * set of those facts, when it has 2 to {@value #MAX_DISJUNCTION} of them.
     */
    private List<int[]> disjunctions(List<int[]> firstAchievers) {
      Map<Integer, IntList> byPredicate = new HashMap<>();
      Map<Integer, Integer> usedBy = new HashMap<>();
      for (int[] row : firstAchievers) {
        java.util.Set<Integer> seen = new java.util.HashSet<>();
        for (int p : row) {
          int c = predicate[p];
          if (c < 0 || simple.containsKey(p)) {
            continue;
          }
          byPredicate.computeIfAbsent(c, k -> new IntList()).add(p);
          if (seen.add(c)) {
            usedBy.merge(c, 1, Integer::sum);
          }
        }
      }
      List<int[]> out = new ArrayList<>();
      for (Map.Entry<Integer, IntList> e : byPredicate.entrySet()) {
        if (usedBy.get(e.getKey()) != firstAchievers.size()) {
          continue;
        }
        int[] set = Arrays.stream(e.getValue().toArray()).distinct().sorted().toArray();
        if (set.length > 1 && set.length <= MAX_DISJUNCTION) {
          out.add(set);
        }
      }
      out.sort(Arrays::compare); // the order found must not depend on hashing
      return out;
    }

    private int addSimple(int f) {
      Integer known = simple.get(f);
      if (known != null) {
        return known;
      }
      int overlapped = disjunctionOf[f];
      if (overlapped >= 0) {
        drop(overlapped);
      }
      int i = add(new int[] {f});
      simple.put(f, i);
      return i;
    }

    /** The disjunctive landmark of the facts (new, or an identical one), or -1 when RHW does not keep it. */
    private int addDisjunctive(int[] set) {
      int existing = -1;
      for (int f : set) {
        if (relaxed.holds(initial, f) || simple.containsKey(f)) {
          return -1;
        }
        if (disjunctionOf[f] >= 0) {
          existing = disjunctionOf[f];
        }
      }
      if (existing >= 0) {
        return Arrays.equals(landmarks.get(existing), set) ? existing : -1;
      }
      int i = add(set);
      for (int f : set) {
        disjunctionOf[f] = i;
      }
      return i;
    }

    private int add(int[] lFacts) {
      landmarks.add(lFacts);
      children.add(new IntList());
      dropped.add(false);
      return landmarks.size() - 1;
    }

    private void drop(int d) {
      dropped.set(d, true);
      for (int f : landmarks.get(d)) {
        disjunctionOf[f] = -1;
      }
    }

    private boolean holdsInitially(int[] lFacts) {
      for (int f : lFacts) {
        if (relaxed.holds(initial, f)) {
          return true;
        }
      }
      return false;
    }

    private LandmarkGraph assemble() {
      int n = landmarks.size();
      int[] renumber = new int[n];
      int kept = 0;
      for (int i = 0; i < n; i++) {
        renumber[i] = dropped.get(i) ? -1 : kept++;
      }
      int[][] factRows = new int[kept][];
      boolean[] goal = new boolean[kept];
      int[][] childRows = new int[kept][];
      int[][] achievers = new int[kept][];
      for (int i = 0; i < n; i++) {
        int k = renumber[i];
        if (k < 0) {
          continue;
        }
        int[] lFacts = landmarks.get(i);
        factRows[k] = lFacts;
        goal[k] = lFacts.length == 1 && relaxed.goalFact[lFacts[0]];
        childRows[k] = Arrays.stream(children.get(i).toArray()).map(c -> renumber[c]).filter(c -> c >= 0)
            .distinct().toArray();
        achievers[k] = lFacts.length == 1 ? addOps[lFacts[0]] : union(lFacts);
      }
      return new LandmarkGraph(factRows, goal, childRows, achievers);
    }

    private int[] union(int[] lFacts) {
      IntList ops = new IntList();
      for (int f : lFacts) {
        ops.addAll(addOps[f]);
      }
      return Arrays.stream(ops.toArray()).distinct().toArray();
    }

    /**
     * Marks in {@link #reached} the facts relaxed-reachable from the initial state by operators adding none of
     * {@code lFacts}, as far as backchaining reads them: it asks only whether the preconditions of {@code
     * lFacts}' achievers are reached, and reached facts stay reached, so the exploration stops once all of
     * them are. (A goal landmark of a tower of 500 things has an achiever whose three preconditions hold in
     * the initial state: one full exploration of 250,000 operators per landmark took 3 s.)
     */
    private void reachWithout(int[] lFacts) {
      Arrays.fill(reached, false);
      Arrays.fill(blocked, false);
      System.arraycopy(relaxed.preconditionCount, 0, unreached, 0, relaxed.operatorCount);
      exploration++;
      missing = 0;
      for (int f : lFacts) {
        for (int o : addOps[f]) {
          blocked[o] = true;
          for (int i = relaxed.preStart[o], end = relaxed.preStart[o + 1]; i < end; i++) {
            int p = relaxed.pre[i];
            if (neededIn[p] != exploration) {
              neededIn[p] = exploration;
              missing++;
            }
          }
        }
      }
      int top = 0;
      for (int f = 0; f < relaxed.factCount; f++) {
        if (relaxed.holds(initial, f)) {
          top = reach(f, top);
        }
      }
      for (int o : relaxed.withoutPreconditions) {
        top = fire(o, top);
      }
      while (top > 0 && missing > 0) {
        int f = stack[--top];
        for (int i = relaxed.needStart[f], end = relaxed.needStart[f + 1]; i < end; i++) {
          int o = relaxed.needOps[i];
          if (--unreached[o] == 0) {
            top = fire(o, top);
          }
        }
      }
    }

    private int fire(int o, int top) {
      if (blocked[o]) {
        return top;
      }
      for (int i = relaxed.addStart[o], end = relaxed.addStart[o + 1]; i < end; i++) {
        int g = relaxed.add[i];
        if (!reached[g]) {
          top = reach(g, top);
        }
      }
      return top;
    }

    private int reach(int f, int top) {
      reached[f] = true;
      stack[top] = f;
      if (neededIn[f] == exploration) {
        missing--;
      }
      return top + 1;
    }

    private boolean allReached(int o) {
      for (int i = relaxed.preStart[o], end = relaxed.preStart[o + 1]; i < end; i++) {
        if (!reached[relaxed.pre[i]]) {
          return false;
        }
      }
      return true;
    }
  }

  /** Per relaxed fact, a number for its predicate (the name's first word), -1 for negated facts. */
  private static int[] predicates(RelaxedTask relaxed) {
    int[] out = new int[relaxed.factCount];
    Arrays.fill(out, -1);
    Map<String, Integer> numbers = new HashMap<>();
    List<String> names = relaxed.task.task.facts();
    for (int f = 0; f < relaxed.task.factCount; f++) {
      String name = names.get(f);
      int start = name.startsWith("(") ? 1 : 0;
      int end = start;
      while (end < name.length() && name.charAt(end) != ' ' && name.charAt(end) != ')') {
        end++;
      }
      out[f] = numbers.computeIfAbsent(name.substring(start, end), k -> numbers.size());
    }
    return out;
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
}
