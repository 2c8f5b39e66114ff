package org.pddls.reasoning.owl.internal.structural;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.apache.jena.graph.Node;

/**
 * The knowledge's axioms in the fragment, as Horn rules over named individuals (the OWL 2 RL reading of each,
 * which for these axioms alone is all that OWL entails about named individuals):
 * <ul>
 *   <li>{@code C ⊑ D} (and both ways for {@code C ≡ D}): {@code C(x) → D(x)};
 *   <li>{@code C ⊑ ∃p.{v}}: {@code C(x) → p(x, v)}; {@code ∃p.{v} ⊑ C}: {@code p(x, v) → C(x)};
 *   <li>{@code C ⊑ ∃p.Self}: {@code C(x) → p(x, x)}; {@code ∃p.Self ⊑ C}: {@code p(x, x) → C(x)};
 *   <li>{@code p ⊑ q}, {@code p ≡ q⁻}, symmetric and transitive {@code p}, domains and ranges;
 *   <li>{@code p1 ∘ ... ∘ pn ⊑ r}, where a link may be {@code owl:topObjectProperty} (any two individuals);
 *   <li>constraints, which never derive: disjoint classes (a violation is an inconsistency), functional
 *       properties (two values would make them the same individual: equality is outside the fragment), data
 *       ranges (a value outside its range is an inconsistency).
 * </ul>
 * Filled by {@link FragmentScan}, read by {@link Closure}.
 */
final class Rules {

  /** A property chain {@code links[0] ∘ ... ∘ links[n-1] ⊑ property}. */
  record Chain(Node property, List<Node> links) {}

  /** A link of a chain: the chain and the link's position in it. */
  record Link(Chain chain, int position) {}

  /** A {@code ∃p.{v}} restriction. */
  record Value(Node property, Node value) {}

  final Map<Node, Set<Node>> superClasses = new HashMap<>();
  final Map<Node, Set<Value>> valuesOfClass = new HashMap<>();
  /** {@code ∃p.{v} ⊑ C}: property → value → classes. */
  final Map<Node, Map<Node, Set<Node>>> classesOfValue = new HashMap<>();
  final Map<Node, Set<Node>> selfOfClass = new HashMap<>();
  final Map<Node, Set<Node>> classesOfSelf = new HashMap<>();
  final Map<Node, Set<Node>> disjoint = new HashMap<>();
  final Map<Node, Set<Node>> superProperties = new HashMap<>();
  final Map<Node, Set<Node>> inverses = new HashMap<>();
  final Map<Node, Set<Node>> domains = new HashMap<>();
  final Map<Node, Set<Node>> ranges = new HashMap<>();
  /** Data property → the datatypes of its ranges. */
  final Map<Node, Set<Node>> dataRanges = new HashMap<>();
  final Set<Node> symmetric = new LinkedHashSet<>();
  final Set<Node> transitive = new LinkedHashSet<>();
  final Set<Node> functional = new LinkedHashSet<>();
  final List<Chain> chains = new ArrayList<>();
  final Map<Node, List<Link>> linksOf = new HashMap<>();

  void subClass(Node c, Node d) {
    add(superClasses, c, d);
  }

  void value(Node c, Node p, Node v, boolean sub, boolean sup) {
    if (sub) {
      valuesOfClass.computeIfAbsent(c, k -> new LinkedHashSet<>()).add(new Value(p, v));
    }
    if (sup) {
      classesOfValue.computeIfAbsent(p, k -> new HashMap<>()).computeIfAbsent(v, k -> new LinkedHashSet<>()).add(c);
    }
  }

  void self(Node c, Node p, boolean sub, boolean sup) {
    if (sub) {
      add(selfOfClass, c, p);
    }
    if (sup) {
      add(classesOfSelf, p, c);
    }
  }

  void disjoint(Node c, Node d) {
    add(disjoint, c, d);
    add(disjoint, d, c);
  }

  void subProperty(Node p, Node q) {
    add(superProperties, p, q);
  }

  void inverse(Node p, Node q) {
    add(inverses, p, q);
    add(inverses, q, p);
  }

  void domain(Node p, Node c) {
    add(domains, p, c);
  }

  void range(Node p, Node c) {
    add(ranges, p, c);
  }

  void dataRange(Node p, Node datatype) {
    add(dataRanges, p, datatype);
  }

  void chain(Node r, List<Node> links) {
    Chain c = new Chain(r, List.copyOf(links));
    chains.add(c);
    for (int i = 0; i < links.size(); i++) {
      linksOf.computeIfAbsent(links.get(i), k -> new ArrayList<>()).add(new Link(c, i));
    }
  }

  /**
   * Whether facts can change a class's or a property's place in the hierarchies: through a chain or a
   * transitive property, the facts of the individuals an instance is linked to reach back to it; through a
   * disjointness or a functional property, they can make a class unsatisfiable (its instance's values would
   * be in disjoint classes, or equal). Without any, the hierarchies are the knowledge's alone.
   */
  boolean hierarchyDependsOnFacts() {
    return !chains.isEmpty() || !transitive.isEmpty() || !disjoint.isEmpty() || !functional.isEmpty();
  }

  /**
   * Whether some rule or constraint reads facts of {@code p}. A fact of a property no rule reads derives
   * nothing, so the closure need not hold it (it is asserted, hence never part of an answer either).
   */
  boolean reads(Node p) {
    return superProperties.containsKey(p) || inverses.containsKey(p) || domains.containsKey(p)
        || ranges.containsKey(p) || dataRanges.containsKey(p) || classesOfValue.containsKey(p)
        || classesOfSelf.containsKey(p) || linksOf.containsKey(p) || symmetric.contains(p)
        || transitive.contains(p) || functional.contains(p);
  }

  /** How many rules and constraints there are (for the log). */
  int size() {
    int n = chains.size() + symmetric.size() + transitive.size() + functional.size();
    for (Map<Node, ? extends java.util.Collection<?>> m : List.of(superClasses, valuesOfClass, selfOfClass,
        classesOfSelf, disjoint, superProperties, inverses, domains, ranges, dataRanges)) {
      for (java.util.Collection<?> c : m.values()) {
        n += c.size();
      }
    }
    return n;
  }

  /** The properties that are not simple in OWL 2 DL's sense: with a chain or a transitive sub-property. */
  Set<Node> nonSimple() {
    Set<Node> out = new LinkedHashSet<>(transitive);
    chains.forEach(c -> out.add(c.property()));
    boolean grew = true;
    while (grew) {
      grew = false;
      for (Node p : List.copyOf(out)) {
        for (Node q : superProperties.getOrDefault(p, Set.of())) {
          grew |= out.add(q);
        }
        for (Node q : inverses.getOrDefault(p, Set.of())) {
          grew |= out.add(q);
        }
      }
    }
    return out;
  }

  private static void add(Map<Node, Set<Node>> map, Node key, Node value) {
    map.computeIfAbsent(key, k -> new LinkedHashSet<>()).add(value);
  }
}
