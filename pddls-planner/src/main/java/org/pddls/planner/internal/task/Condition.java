package org.pddls.planner.internal.task;

import java.util.BitSet;
import java.util.List;

/**
 * A conjunction: every positive fact holds, no negative fact holds, every numeric condition holds.
 * Fact id arrays are sorted and free of duplicates (the grounder ensures it; the search relies on it).
 */
public record Condition(int[] positive, int[] negative, List<NumericCondition> numeric) {

  public static final Condition TRUE = new Condition(new int[0], new int[0], List.of());

  public Condition {
    positive = positive.clone();
    negative = negative.clone();
    numeric = List.copyOf(numeric);
  }

  public boolean holds(BitSet facts, double[] values) {
    for (int fact : positive) {
      if (!facts.get(fact)) {
        return false;
      }
    }
    for (int fact : negative) {
      if (facts.get(fact)) {
        return false;
      }
    }
    for (NumericCondition condition : numeric) {
      if (!condition.holds(values)) {
        return false;
      }
    }
    return true;
  }

  public boolean isTrue() {
    return positive.length == 0 && negative.length == 0 && numeric.isEmpty();
  }

  // Arrays are read-only by convention: accessors hand out the record's own arrays (no copy per call in
  // the search's inner loop); callers must not write to them.
}
