package org.pddls.core.check.internal;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.pddls.core.model.TypedName;

/**
 * The type hierarchy of a domain. A type is declared by appearing in {@code :types}, on either side of a
 * {@code -}: benchmarks routinely name a parent ({@code truck airplane - vehicle}) without listing it again,
 * and every planner accepts that. {@code object} is the implicit root.
 */
final class TypeTable {

  static final String OBJECT = "object";

  /** Parents of each declared type, by key; a type without a written parent has {@code object}. */
  private final Map<String, List<String>> parents = new LinkedHashMap<>();
  private final Map<String, Set<String>> ancestors = new HashMap<>();

  TypeTable(List<TypedName> types) {
    parents.put(OBJECT, new ArrayList<>());
    for (TypedName t : types) {
      List<String> own = parents.computeIfAbsent(Names.key(t.name()), k -> new ArrayList<>());
      if (t.type() != null) {
        for (String parent : Names.typeKeys(t.type())) {
          if (!own.contains(parent)) {
            own.add(parent);
          }
          parents.computeIfAbsent(parent, k -> new ArrayList<>());
        }
      }
    }
  }

  boolean isDeclared(String key) {
    return parents.containsKey(key);
  }

  /** Whether every primitive type of the list is declared. */
  boolean allDeclared(List<String> keys) {
    for (String k : keys) {
      if (!isDeclared(k)) {
        return false;
      }
    }
    return true;
  }

  /** True if {@code sub} is {@code sup} or one of its descendants; {@code object} is above everything. */
  boolean isSubtype(String sub, String sup) {
    return sup.equals(OBJECT) || sub.equals(sup) || ancestorsOf(sub).contains(sup);
  }

  /** Some type of {@code values} is a subtype of some type of {@code params}. */
  boolean anySubtype(List<String> values, List<String> params) {
    for (String v : values) {
      for (String p : params) {
        if (isSubtype(v, p)) {
          return true;
        }
      }
    }
    return false;
  }

  /** The types on a cycle of the hierarchy, each reported once, by key. */
  Set<String> typesOnCycles() {
    Set<String> onCycle = new HashSet<>();
    for (String start : parents.keySet()) {
      // A type is on a cycle when it is among its own strict ancestors.
      Deque<String> todo = new ArrayDeque<>(parents.get(start));
      Set<String> seen = new HashSet<>();
      while (!todo.isEmpty()) {
        String t = todo.pop();
        if (t.equals(start)) {
          onCycle.add(start);
          break;
        }
        if (seen.add(t)) {
          todo.addAll(parents.getOrDefault(t, List.of()));
        }
      }
    }
    return onCycle;
  }

  /** The strict ancestors; memoised, and computed by a graph walk so that cycles cannot loop. */
  Set<String> ancestorsOf(String key) {
    Set<String> known = ancestors.get(key);
    if (known != null) {
      return known;
    }
    Set<String> result = new HashSet<>();
    Deque<String> todo = new ArrayDeque<>(parents.getOrDefault(key, List.of()));
    while (!todo.isEmpty()) {
      String t = todo.pop();
      if (result.add(t)) {
        todo.addAll(parents.getOrDefault(t, List.of()));
      }
    }
    ancestors.put(key, result);
    return result;
  }
}
