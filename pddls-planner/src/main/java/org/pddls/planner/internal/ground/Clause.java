package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.pddls.planner.internal.task.NumericCondition;

/** A conjunction of ground literals (sorted atom ids) and numeric conditions, over atom-table ids. */
record Clause(int[] positive, int[] negative, List<NumericCondition> numeric) {

  static final Clause TRUE = new Clause(new int[0], new int[0], List.of());

  static Clause of(GroundFormula.Lit lit) {
    int[] one = {lit.atom()};
    return lit.positive() ? new Clause(one, new int[0], List.of()) : new Clause(new int[0], one, List.of());
  }

  static Clause of(NumericCondition condition) {
    return new Clause(new int[0], new int[0], List.of(condition));
  }

  /** The conjunction of both, or null when it is contradictory (an atom both required and forbidden). */
  Clause and(Clause other) {
    int[] pos = union(positive, other.positive);
    int[] neg = union(negative, other.negative);
    if (intersects(pos, neg)) {
      return null;
    }
    List<NumericCondition> num = numeric;
    if (!other.numeric.isEmpty()) {
      num = new ArrayList<>(numeric);
      for (NumericCondition c : other.numeric) {
        if (!num.contains(c)) {
          num.add(c);
        }
      }
    }
    return new Clause(pos, neg, num);
  }

  static int[] union(int[] a, int[] b) {
    if (b.length == 0) {
      return a;
    }
    if (a.length == 0) {
      return b;
    }
    int[] out = new int[a.length + b.length];
    int i = 0;
    int j = 0;
    int n = 0;
    while (i < a.length || j < b.length) {
      int v;
      if (j == b.length || (i < a.length && a[i] < b[j])) {
        v = a[i++];
      } else if (i == a.length || b[j] < a[i]) {
        v = b[j++];
      } else {
        v = a[i++];
        j++;
      }
      out[n++] = v;
    }
    return Arrays.copyOf(out, n);
  }

  static boolean intersects(int[] a, int[] b) {
    int i = 0;
    int j = 0;
    while (i < a.length && j < b.length) {
      if (a[i] == b[j]) {
        return true;
      } else if (a[i] < b[j]) {
        i++;
      } else {
        j++;
      }
    }
    return false;
  }

  @Override
  public boolean equals(Object o) {
    return o instanceof Clause c && Arrays.equals(c.positive, positive) && Arrays.equals(c.negative, negative)
        && c.numeric.equals(numeric);
  }

  @Override
  public int hashCode() {
    return AtomHash.of(positive) * 31 + AtomHash.of(negative);
  }
}
