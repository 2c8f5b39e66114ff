package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/** Ground function terms {@code [function, args...]}: their initial values and the ids of fluent ones. */
final class NumericTable {

  private record Key(int[] term) {
    @Override
    public boolean equals(Object o) {
      return o instanceof Key k && Arrays.equals(k.term, term);
    }

    @Override
    public int hashCode() {
      return AtomHash.of(term);
    }
  }

  private final Map<Key, Double> initial = new HashMap<>();
  private final Map<Key, Integer> ids = new HashMap<>();
  private final List<int[]> terms = new ArrayList<>();

  void setInitial(int[] term, double value) {
    initial.put(new Key(term), value);
  }

  /** NaN when the problem gives no value. */
  double initial(int[] term) {
    return initial.getOrDefault(new Key(term), Double.NaN);
  }

  int variable(int[] term) {
    return ids.computeIfAbsent(new Key(term), k -> {
      terms.add(term);
      return terms.size() - 1;
    });
  }

  int size() {
    return terms.size();
  }

  int[] term(int id) {
    return terms.get(id);
  }

  double initialOf(int id) {
    return initial(terms.get(id));
  }
}
