package org.pddls.resolver.internal;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.OWL;

/**
 * IRIs proven to denote one thing ({@code owl:equivalentClass}, {@code owl:equivalentProperty}, {@code
 * owl:sameAs}, asserted or inferred), as a union-find: {@link #canonical(String)} is the same for IRIs of one
 * class. Remembers, per IRI, the axiom that joined it, for the report. Not thread-safe; one per use.
 */
public final class Equivalences {

  private static final List<Node> LINKS =
      List.of(OWL.equivalentClass.asNode(), OWL.equivalentProperty.asNode(), OWL.sameAs.asNode());

  private final Map<String, String> parent = new HashMap<>();
  private final Map<String, String> via = new HashMap<>();

  /** Adds every equivalence triple between IRIs of {@code graph}. */
  public Equivalences addAll(Graph graph) {
    for (Node p : LINKS) {
      graph.find(Node.ANY, p, Node.ANY).forEachRemaining(this::add);
    }
    return this;
  }

  private void add(Triple t) {
    if (t.getSubject().isURI() && t.getObject().isURI()) {
      union(t.getSubject().getURI(), t.getObject().getURI(), "owl:" + t.getPredicate().getLocalName());
    }
  }

  public void union(String a, String b, String reason) {
    String ra = canonical(a);
    String rb = canonical(b);
    if (!ra.equals(rb)) {
      // The smaller IRI is the root, so that the canonical IRI does not depend on the order of the triples.
      String root = ra.compareTo(rb) < 0 ? ra : rb;
      String child = root.equals(ra) ? rb : ra;
      parent.put(child, root);
      via.putIfAbsent(a, reason);
      via.putIfAbsent(b, reason);
    }
  }

  public String canonical(String iri) {
    String r = iri;
    while (parent.containsKey(r)) {
      r = parent.get(r);
    }
    String c = iri;
    while (!c.equals(r)) {
      String next = parent.get(c);
      parent.put(c, r);
      c = next;
    }
    return r;
  }

  /** The axiom that made {@code iri} equivalent to another, or null. */
  public String reason(String iri) {
    return via.get(iri);
  }

  public Equivalences copy() {
    Equivalences e = new Equivalences();
    e.parent.putAll(parent);
    e.via.putAll(via);
    return e;
  }
}
