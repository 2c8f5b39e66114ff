package org.pddls.planner.validate.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * A state of the plan's execution: the true ground atoms, indexed by predicate so that a quantifier can
 * walk the facts of one predicate instead of every tuple of objects, and the numeric fluents that have a
 * value (absent means undefined). Mutable: the validator replays one plan on one state.
 */
final class State {
  private final List<Set<Tuple>> facts = new ArrayList<>();
  // Per predicate: (argument position, object) -> the facts with that object there; what a guarded
  // quantifier with one argument already bound walks instead of all the predicate's facts.
  private final List<Map<Long, Set<Tuple>>> byArgument = new ArrayList<>();
  private final Map<FluentKey, Double> fluents = new HashMap<>();

  /** A ground numeric fluent: a function id and its arguments. */
  record FluentKey(int function, Tuple arguments) {}

  Set<Tuple> facts(int predicate) {
    while (facts.size() <= predicate) {
      facts.add(new HashSet<>());
      byArgument.add(new HashMap<>());
    }
    return facts.get(predicate);
  }

  /** The facts of {@code predicate} with {@code object} at {@code position}. */
  Set<Tuple> facts(int predicate, int position, int object) {
    facts(predicate);
    return byArgument.get(predicate).getOrDefault(key(position, object), Set.of());
  }

  private static long key(int position, int object) {
    return ((long) position << 32) | (object & 0xffffffffL);
  }

  boolean holds(int predicate, Tuple arguments) {
    return predicate < facts.size() && facts.get(predicate).contains(arguments);
  }

  void add(int predicate, Tuple arguments) {
    if (facts(predicate).add(arguments)) {
      Map<Long, Set<Tuple>> index = byArgument.get(predicate);
      for (int i = 0; i < arguments.size(); i++) {
        index.computeIfAbsent(key(i, arguments.get(i)), k -> new HashSet<>()).add(arguments);
      }
    }
  }

  void delete(int predicate, Tuple arguments) {
    if (predicate < facts.size() && facts.get(predicate).remove(arguments)) {
      Map<Long, Set<Tuple>> index = byArgument.get(predicate);
      for (int i = 0; i < arguments.size(); i++) {
        Set<Tuple> bucket = index.get(key(i, arguments.get(i)));
        if (bucket != null) {
          bucket.remove(arguments);
        }
      }
    }
  }

  void clear(int predicate) {
    facts(predicate).clear();
    byArgument.get(predicate).clear();
  }

  /** The fluent's value, or null when it is undefined. */
  Double value(FluentKey key) {
    return fluents.get(key);
  }

  void set(FluentKey key, double value) {
    fluents.put(key, value);
  }
}
