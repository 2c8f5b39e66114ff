package org.pddls.planner.internal.search;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.pddls.planner.internal.task.GroundAxiom;

/**
 * How the relaxation reaches "not d" for a derived fact d, as Fast Downward's default
 * ({@code axioms=approximate_negative_cycles}): d is false when every one of its axioms has a false
 * body literal, so "not d" has one rule per way of picking such a literal from each axiom (the DNF of
 * the conjunction of the negated bodies; a task fact's negation is its "not" fact, a negated fact's
 * negation the fact). A derived fact on a cycle of dependencies gets one rule with no condition (its
 * negation is free): exact rules there would be circular. So does one whose rules would pass
 * {@link #MAX_CLAUSES}, an over-approximation as well. A numeric condition's negation counts as true,
 * so an axiom with one constrains nothing.
 */
final class NegatedAxioms {

  /** Above this many rules for one "not d", it is free instead. */
  static final int MAX_CLAUSES = 256;

  /** One rule for "not d": these facts hold and these do not. Sorted, without duplicates. */
  record Clause(int[] positive, int[] negative) {}

  private static final List<Clause> FREE = List.of(new Clause(new int[0], new int[0]));

  private final List<GroundAxiom> axioms;
  /** Per fact, the axioms deriving it ({@code byHead[f]}), null for a fact that is not derived. */
  private final int[][] byHead;
  private final boolean[] cyclic;
  private final List<Clause>[] clauses;

  @SuppressWarnings("unchecked")
  NegatedAxioms(List<GroundAxiom> axioms, int factCount) {
    this.axioms = axioms;
    IntList[] heads = new IntList[factCount];
    for (int a = 0; a < axioms.size(); a++) {
      int h = axioms.get(a).head();
      if (heads[h] == null) {
        heads[h] = new IntList();
      }
      heads[h].add(a);
    }
    byHead = new int[factCount][];
    for (int f = 0; f < factCount; f++) {
      byHead[f] = heads[f] == null ? null : heads[f].toArray();
    }
    cyclic = cyclic(factCount);
    clauses = new List[factCount];
  }

  boolean isDerived(int fact) {
    return byHead[fact] != null;
  }

  /** The rules of "not fact": none for a task fact (only deletes reach it), computed once per derived fact. */
  List<Clause> clauses(int fact) {
    if (byHead[fact] == null) {
      return List.of();
    }
    if (clauses[fact] == null) {
      clauses[fact] = cyclic[fact] ? FREE : exact(fact);
    }
    return clauses[fact];
  }

  /** Every fact that some rule of "not fact" negates. */
  int[] negatedIn(int fact) {
    IntList out = new IntList();
    for (Clause c : clauses(fact)) {
      out.addAll(c.negative());
    }
    return sortedSet(out);
  }

  private List<Clause> exact(int fact) {
    // Each partial rule as sorted literals: fact f positive is 2f, negative 2f + 1.
    Set<List<Integer>> rules = new HashSet<>();
    rules.add(List.of());
    for (int a : byHead[fact]) {
      GroundAxiom axiom = axioms.get(a);
      if (!axiom.condition().numeric().isEmpty()) {
        continue;
      }
      IntList options = new IntList();
      for (int f : axiom.condition().positive()) {
        options.add(2 * f + 1);
      }
      for (int f : axiom.condition().negative()) {
        options.add(2 * f);
      }
      Set<List<Integer>> next = new HashSet<>();
      for (List<Integer> rule : rules) {
        for (int i = 0; i < options.size(); i++) {
          int literal = options.get(i);
          if (rule.contains(literal ^ 1)) {
            continue;
          }
          List<Integer> extended = new ArrayList<>(rule);
          if (!extended.contains(literal)) {
            extended.add(literal);
            extended.sort(null);
          }
          next.add(List.copyOf(extended));
        }
      }
      if (next.size() > MAX_CLAUSES) {
        return FREE;
      }
      rules = next;
      if (rules.isEmpty()) {
        break; // an axiom with a true body: d always holds, "not d" is unreachable
      }
    }
    List<Clause> out = new ArrayList<>();
    for (List<Integer> rule : rules) {
      IntList positive = new IntList();
      IntList negative = new IntList();
      for (int literal : rule) {
        ((literal & 1) == 0 ? positive : negative).add(literal >>> 1);
      }
      out.add(new Clause(sortedSet(positive), sortedSet(negative)));
    }
    out.sort((x, y) -> {
      int c = Arrays.compare(x.positive(), y.positive());
      return c != 0 ? c : Arrays.compare(x.negative(), y.negative());
    });
    return out;
  }

  /** The derived facts on a cycle of the dependency graph (head to every derived fact of a body). */
  private boolean[] cyclic(int factCount) {
    // Tarjan's strongly connected components, iteratively.
    int[] index = new int[factCount];
    int[] low = new int[factCount];
    Arrays.fill(index, -1);
    boolean[] onStack = new boolean[factCount];
    boolean[] out = new boolean[factCount];
    int[] stack = new int[factCount];
    int top = 0;
    int[] callFact = new int[factCount];
    int[] callEdge = new int[factCount];
    int counter = 0;
    int[][] successors = new int[factCount][];
    for (int f = 0; f < factCount; f++) {
      successors[f] = byHead[f] == null ? null : successors(f);
    }
    for (int root = 0; root < factCount; root++) {
      if (byHead[root] == null || index[root] >= 0) {
        continue;
      }
      int depth = 0;
      callFact[0] = root;
      callEdge[0] = 0;
      index[root] = low[root] = counter++;
      stack[top++] = root;
      onStack[root] = true;
      while (depth >= 0) {
        int v = callFact[depth];
        if (callEdge[depth] < successors[v].length) {
          int w = successors[v][callEdge[depth]++];
          if (w == v) {
            out[v] = true;
          } else if (index[w] < 0) {
            index[w] = low[w] = counter++;
            stack[top++] = w;
            onStack[w] = true;
            depth++;
            callFact[depth] = w;
            callEdge[depth] = 0;
          } else if (onStack[w]) {
            low[v] = Math.min(low[v], index[w]);
          }
          continue;
        }
        if (low[v] == index[v]) {
          int size = 0;
          int start = top;
          do {
            start--;
            size++;
          } while (stack[start] != v);
          for (int i = start; i < top; i++) {
            onStack[stack[i]] = false;
            if (size > 1) {
              out[stack[i]] = true;
            }
          }
          top = start;
        }
        depth--;
        if (depth >= 0) {
          int parent = callFact[depth];
          low[parent] = Math.min(low[parent], low[v]);
        }
      }
    }
    return out;
  }

  private int[] successors(int fact) {
    IntList out = new IntList();
    for (int a : byHead[fact]) {
      for (int f : axioms.get(a).condition().positive()) {
        if (byHead[f] != null) {
          out.add(f);
        }
      }
      for (int f : axioms.get(a).condition().negative()) {
        if (byHead[f] != null) {
          out.add(f);
        }
      }
    }
    return sortedSet(out);
  }

  private static int[] sortedSet(IntList list) {
    return Arrays.stream(list.toArray()).sorted().distinct().toArray();
  }
}
