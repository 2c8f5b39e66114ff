package org.pddls.reasoning.owl.internal.structural;

import java.util.ArrayList;
import java.util.EnumSet;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;

/**
 * What a knowledge base inside the fragment says in OWL terms: the kind of each IRI, its axioms as {@link
 * Rules}, the assertions one scan read (class, object property and data property assertions), and the IRIs its
 * logical axioms mention (not declarations, not annotations). Mutable while {@link FragmentScan} fills it;
 * {@link #copy()} gives the base to which a call's extra facts are added: the same kinds, mentions and rules,
 * no assertions (the extra facts' own are read into it).
 */
final class Signature {

  final Map<Node, EnumSet<Kind>> kinds;
  final Rules rules;
  final Set<String> mentioned;
  /** Individual → its asserted named classes (owl:Thing left out). */
  final Map<Node, Set<Node>> types = new LinkedHashMap<>();
  /** Object property assertions. */
  final List<Triple> edges = new ArrayList<>();
  /** Data property assertions. */
  final List<Triple> values = new ArrayList<>();
  /**
   * Extra facts only: the hierarchy triples among them ({@code rdfs:subClassOf}, {@code owl:equivalentClass},
   * {@code rdfs:subPropertyOf}, {@code owl:equivalentProperty} between named terms), which must already be
   * entailed (an earlier round's inferences) to keep the call in the fragment.
   */
  final List<Triple> hierarchyClaims = new ArrayList<>();

  Signature() {
    this(new LinkedHashMap<>(), new Rules(), new HashSet<>());
  }

  private Signature(Map<Node, EnumSet<Kind>> kinds, Rules rules, Set<String> mentioned) {
    this.kinds = kinds;
    this.rules = rules;
    this.mentioned = mentioned;
  }

  Signature copy() {
    Map<Node, EnumSet<Kind>> k = new LinkedHashMap<>();
    kinds.forEach((n, v) -> k.put(n, EnumSet.copyOf(v)));
    return new Signature(k, rules, new HashSet<>(mentioned));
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

  /** The IRIs of one kind. */
  Set<Node> all(Kind kind) {
    Set<Node> out = new LinkedHashSet<>();
    kinds.forEach((n, k) -> {
      if (k.contains(kind)) {
        out.add(n);
      }
    });
    return out;
  }

  Set<String> individualIris() {
    Set<String> out = new HashSet<>();
    all(Kind.INDIVIDUAL).forEach(n -> out.add(n.getURI()));
    return out;
  }
}
