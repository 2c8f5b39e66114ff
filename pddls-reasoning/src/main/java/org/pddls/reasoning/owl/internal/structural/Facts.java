package org.pddls.reasoning.owl.internal.structural;

import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.Map;
import java.util.Set;
import org.apache.jena.graph.Node;

/**
 * What holds of named individuals: their classes, the object property edges between them and their data
 * values. A layer over a parent ({@code null} for the knowledge's own facts): a call's extra facts, or one
 * question's hypothesis, are a layer over the knowledge's closure, which is computed once and never changed
 * by them. Lookups see the layer and its parents; additions go to the layer only.
 */
final class Facts {

  private final Facts parent;
  private final Map<Node, Set<Node>> types = new HashMap<>();
  /** property → subject → objects. */
  private final Map<Node, Map<Node, Set<Node>>> out = new HashMap<>();
  /** property → object → subjects. */
  private final Map<Node, Map<Node, Set<Node>>> in = new HashMap<>();
  /** data property → subject → literals. */
  private final Map<Node, Map<Node, Set<Node>>> values = new HashMap<>();

  Facts(Facts parent) {
    this.parent = parent;
  }

  boolean hasType(Node x, Node c) {
    return contains(types.get(x), c) || (parent != null && parent.hasType(x, c));
  }

  boolean hasEdge(Node p, Node x, Node y) {
    return contains(inner(out, p, x), y) || (parent != null && parent.hasEdge(p, x, y));
  }

  boolean hasValue(Node p, Node x, Node v) {
    return contains(inner(values, p, x), v) || (parent != null && parent.hasValue(p, x, v));
  }

  /** True if new (the caller then propagates it). */
  boolean addType(Node x, Node c) {
    if (hasType(x, c)) {
      return false;
    }
    types.computeIfAbsent(x, k -> new LinkedHashSet<>()).add(c);
    return true;
  }

  boolean addEdge(Node p, Node x, Node y) {
    if (hasEdge(p, x, y)) {
      return false;
    }
    put(out, p, x, y);
    put(in, p, y, x);
    return true;
  }

  boolean addValue(Node p, Node x, Node v) {
    if (hasValue(p, x, v)) {
      return false;
    }
    put(values, p, x, v);
    return true;
  }

  /** Every class of {@code x}, in this layer and its parents. */
  Set<Node> types(Node x) {
    return union(f -> f.types.get(x));
  }

  Set<Node> objects(Node p, Node x) {
    return union(f -> inner(f.out, p, x));
  }

  Set<Node> subjects(Node p, Node y) {
    return union(f -> inner(f.in, p, y));
  }

  Set<Node> values(Node p, Node x) {
    return union(f -> inner(f.values, p, x));
  }

  /** The individuals with a {@code p} edge from them (a chain's link after {@code owl:topObjectProperty}). */
  Set<Node> allSubjects(Node p) {
    return keys(f -> f.out.get(p));
  }

  /** The individuals with a {@code p} edge to them (a chain's link before {@code owl:topObjectProperty}). */
  Set<Node> allObjects(Node p) {
    return keys(f -> f.in.get(p));
  }

  /** Every edge of {@code p}, visited as (subject, object). */
  void forEachEdge(Node p, java.util.function.BiConsumer<Node, Node> visit) {
    for (Facts f = this; f != null; f = f.parent) {
      Map<Node, Set<Node>> m = f.out.get(p);
      if (m != null) {
        m.forEach((x, ys) -> ys.forEach(y -> visit.accept(x, y)));
      }
    }
  }

  /** The object properties with an edge in this layer or a parent. */
  Set<Node> edgeProperties() {
    Set<Node> all = new LinkedHashSet<>();
    for (Facts f = this; f != null; f = f.parent) {
      all.addAll(f.out.keySet());
    }
    return all;
  }

  private Set<Node> union(java.util.function.Function<Facts, Set<Node>> part) {
    Set<Node> own = part.apply(this);
    if (parent == null) {
      return own == null ? Set.of() : own;
    }
    Set<Node> above = parent.union(part);
    if (own == null || own.isEmpty()) {
      return above;
    }
    if (above.isEmpty()) {
      return own;
    }
    Set<Node> all = new LinkedHashSet<>(above);
    all.addAll(own);
    return all;
  }

  private Set<Node> keys(java.util.function.Function<Facts, Map<Node, ?>> part) {
    Set<Node> all = new LinkedHashSet<>();
    for (Facts f = this; f != null; f = f.parent) {
      Map<Node, ?> m = part.apply(f);
      if (m != null) {
        all.addAll(m.keySet());
      }
    }
    return all;
  }

  private static Set<Node> inner(Map<Node, Map<Node, Set<Node>>> map, Node p, Node x) {
    Map<Node, Set<Node>> m = map.get(p);
    return m == null ? null : m.get(x);
  }

  private static void put(Map<Node, Map<Node, Set<Node>>> map, Node p, Node x, Node y) {
    map.computeIfAbsent(p, k -> new HashMap<>()).computeIfAbsent(x, k -> new LinkedHashSet<>()).add(y);
  }

  private static boolean contains(Set<Node> set, Node n) {
    return set != null && set.contains(n);
  }
}
