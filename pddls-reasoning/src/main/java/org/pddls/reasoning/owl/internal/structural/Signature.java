package org.pddls.reasoning.owl.internal.structural;

import java.util.EnumSet;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.Map;
import java.util.Set;
import org.apache.jena.graph.Node;

/**
 * What a knowledge base inside the fragment says in OWL terms: the kind of each IRI, the asserted class
 * assertions, the asserted subclass edges, and the IRIs its logical axioms mention (class and property
 * assertions, subclass axioms; not declarations, not annotations). Mutable while {@link FragmentScan} fills
 * it; {@link #copy()} gives the base to which a call's extra facts are added.
 */
final class Signature {

  final Map<Node, EnumSet<Kind>> kinds;
  /** Individual → its asserted named classes (owl:Thing left out). */
  final Map<Node, Set<Node>> types;
  /** Class → its asserted superclasses (owl:Thing left out). */
  final Map<Node, Set<Node>> supers;
  final Set<String> mentioned;

  Signature() {
    this(new LinkedHashMap<>(), new LinkedHashMap<>(), new HashMap<>(), new HashSet<>());
  }

  private Signature(Map<Node, EnumSet<Kind>> kinds, Map<Node, Set<Node>> types, Map<Node, Set<Node>> supers,
      Set<String> mentioned) {
    this.kinds = kinds;
    this.types = types;
    this.supers = supers;
    this.mentioned = mentioned;
  }

  Signature copy() {
    Map<Node, EnumSet<Kind>> k = new LinkedHashMap<>();
    kinds.forEach((n, v) -> k.put(n, EnumSet.copyOf(v)));
    Map<Node, Set<Node>> t = new LinkedHashMap<>();
    types.forEach((n, v) -> t.put(n, new LinkedHashSet<>(v)));
    Map<Node, Set<Node>> s = new HashMap<>();
    supers.forEach((n, v) -> s.put(n, new LinkedHashSet<>(v)));
    return new Signature(k, t, s, new HashSet<>(mentioned));
  }

  void kind(Node iri, Kind kind) {
    kinds.computeIfAbsent(iri, n -> EnumSet.noneOf(Kind.class)).add(kind);
  }

  boolean is(Node iri, Kind kind) {
    EnumSet<Kind> k = kinds.get(iri);
    return k != null && k.contains(kind);
  }

  /** The property kind {@code p} has: its declared one, else (undeclared) an annotation property. */
  Kind propertyKind(Node p) {
    EnumSet<Kind> k = kinds.get(p);
    if (k != null) {
      for (Kind x : k) {
        if (x.property()) {
          return x;
        }
      }
    }
    return Kind.ANNOTATION_PROPERTY;
  }

  void mention(Node... nodes) {
    for (Node n : nodes) {
      if (n.isURI()) {
        mentioned.add(n.getURI());
      }
    }
  }

  Set<String> individualIris() {
    Set<String> out = new HashSet<>();
    kinds.forEach((n, k) -> {
      if (k.contains(Kind.INDIVIDUAL)) {
        out.add(n.getURI());
      }
    });
    return out;
  }
}
