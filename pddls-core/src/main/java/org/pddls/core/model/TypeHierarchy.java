package org.pddls.core.model;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Collection;
import java.util.Collections;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.function.BiPredicate;

/**
 * The type hierarchy of a domain, closed transitively. A type is declared by appearing in {@code :types} on
 * either side of a {@code -} (benchmarks name a parent without listing it again); a type declared several
 * times has all the parents written; {@code (either a b)} as a parent makes both parents. {@code object} is
 * the implicit root, above every type. Types are given and returned as {@link PddlNames#key keys}.
 *
 * <p>Immutable and thread-safe; closures are computed on first use by a graph walk, so a cyclic hierarchy
 * (an error the checker reports) cannot loop.
 */
public final class TypeHierarchy {

  /** The root type. */
  public static final String OBJECT = "object";

  private final Map<String, Set<String>> parents;
  private final Map<String, Set<String>> children;
  private final Map<String, Set<String>> ancestors = new ConcurrentHashMap<>();
  private final Map<String, Set<String>> descendants = new ConcurrentHashMap<>();

  private TypeHierarchy(Map<String, Set<String>> parents, Map<String, Set<String>> children) {
    this.parents = parents;
    this.children = children;
  }

  public static TypeHierarchy of(Domain domain) {
    return of(domain.types());
  }

  /** The hierarchy of a {@code :types} list. */
  public static TypeHierarchy of(List<TypedName> types) {
    Map<String, Set<String>> parents = new LinkedHashMap<>();
    Map<String, Set<String>> children = new LinkedHashMap<>();
    parents.put(OBJECT, new LinkedHashSet<>());
    children.put(OBJECT, new LinkedHashSet<>());
    for (TypedName t : types) {
      String key = PddlNames.key(t.name());
      Set<String> own = parents.computeIfAbsent(key, k -> new LinkedHashSet<>());
      children.computeIfAbsent(key, k -> new LinkedHashSet<>());
      if (t.type() != null) {
        for (String name : t.type().names()) {
          String parent = PddlNames.key(name);
          own.add(parent);
          parents.computeIfAbsent(parent, k -> new LinkedHashSet<>());
          children.computeIfAbsent(parent, k -> new LinkedHashSet<>()).add(key);
        }
      }
    }
    parents.replaceAll((k, v) -> Collections.unmodifiableSet(v));
    children.replaceAll((k, v) -> Collections.unmodifiableSet(v));
    return new TypeHierarchy(parents, children);
  }

  /** The declared types, {@code object} first, then in declaration order. */
  public Set<String> types() {
    return Collections.unmodifiableSet(parents.keySet());
  }

  public boolean isDeclared(String type) {
    return parents.containsKey(PddlNames.key(type));
  }

  /** The strict ancestors, through every parent ({@code object} only where written). */
  public Set<String> ancestors(String type) {
    return ancestors.computeIfAbsent(PddlNames.key(type), k -> closure(k, parents));
  }

  /** The strict descendants, through every declaration that names the type as a parent. */
  public Set<String> descendants(String type) {
    return descendants.computeIfAbsent(PddlNames.key(type), k -> closure(k, children));
  }

  /** The type, its ancestors and {@code object}: every type an object of {@code type} has. */
  public Set<String> selfAndAncestors(String type) {
    String key = PddlNames.key(type);
    Set<String> all = new LinkedHashSet<>();
    all.add(key);
    all.addAll(ancestors(key));
    all.add(OBJECT);
    return Collections.unmodifiableSet(all);
  }

  /** Whether {@code sub} is {@code sup} or below it; everything is below {@code object}. */
  public boolean isSubtype(String sub, String sup) {
    String subKey = PddlNames.key(sub);
    String supKey = PddlNames.key(sup);
    return supKey.equals(OBJECT) || subKey.equals(supKey) || ancestors(subKey).contains(supKey);
  }

  /**
   * Whether a value of type {@code value} may stand where {@code wanted} is asked: some primitive type of the
   * value is below some primitive type wanted. {@code null} means no type written, i.e. {@code object}.
   */
  public boolean fits(Type value, Type wanted) {
    return wanted == null || anySubtype(keys(value), keys(wanted));
  }

  /** Whether some type of {@code values} is below some type of {@code wanted}. */
  public boolean anySubtype(Collection<String> values, Collection<String> wanted) {
    for (String v : values) {
      for (String w : wanted) {
        if (isSubtype(v, w)) {
          return true;
        }
      }
    }
    return false;
  }

  /** Whether every type of {@code types} is declared. */
  public boolean allDeclared(Collection<String> types) {
    for (String t : types) {
      if (!isDeclared(t)) {
        return false;
      }
    }
    return true;
  }

  /** The keys of the primitive types a type covers; {@code null} (no type written) is {@code object}. */
  public static List<String> keys(Type type) {
    if (type == null) {
      return List.of(OBJECT);
    }
    List<String> names = type.names();
    if (names.size() == 1) {
      return List.of(PddlNames.key(names.get(0)));
    }
    List<String> keys = new ArrayList<>(names.size());
    for (String n : names) {
      keys.add(PddlNames.key(n));
    }
    return keys;
  }

  /** The types on a cycle of the hierarchy (types that are their own strict ancestor). */
  public Set<String> typesOnCycles() {
    Set<String> onCycle = new LinkedHashSet<>();
    for (String type : parents.keySet()) {
      if (ancestors(type).contains(type)) {
        onCycle.add(type);
      }
    }
    return onCycle;
  }

  /**
   * Of {@code candidates}, the first that no other candidate lies strictly below; the hierarchy's order is
   * widened by {@code alsoBelow(sub, sup)} (e.g. a subclass axiom of the knowledge). Candidates are names as
   * written and returned as written.
   */
  public String mostSpecific(List<String> candidates, BiPredicate<String, String> alsoBelow) {
    BiPredicate<String, String> below = (a, b) -> isSubtype(a, b) || alsoBelow.test(a, b);
    for (String candidate : candidates) {
      boolean hasSub = false;
      for (String other : candidates) {
        if (!PddlNames.same(other, candidate) && below.test(other, candidate) && !below.test(candidate, other)) {
          hasSub = true;
          break;
        }
      }
      if (!hasSub) {
        return candidate;
      }
    }
    return candidates.get(0);
  }

  /** Of {@code candidates}, the first that no other candidate lies strictly below. */
  public String mostSpecific(List<String> candidates) {
    return mostSpecific(candidates, (a, b) -> false);
  }

  private static Set<String> closure(String start, Map<String, Set<String>> edges) {
    Set<String> result = new LinkedHashSet<>();
    Deque<String> todo = new ArrayDeque<>(edges.getOrDefault(start, Set.of()));
    while (!todo.isEmpty()) {
      String t = todo.pop();
      if (result.add(t)) {
        todo.addAll(edges.getOrDefault(t, Set.of()));
      }
    }
    return Collections.unmodifiableSet(result);
  }
}
