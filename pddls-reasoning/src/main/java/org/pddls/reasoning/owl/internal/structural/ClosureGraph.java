package org.pddls.reasoning.owl.internal.structural;

import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.OWL2;
import org.apache.jena.vocabulary.RDFS;
import org.pddls.reasoning.kb.internal.Graphs;
import org.pddls.reasoning.owl.ReasonerSettings;

/**
 * The inferred triples of a signature inside the fragment, as HermiT's materialization gives them (see
 * {@code owl.internal.Materializer}): per individual asked for, every class it belongs to (owl:Thing left
 * out); between named classes, {@code rdfs:subClassOf} to every strict superclass and {@code
 * owl:equivalentClass} within a cycle. No {@code owl:sameAs}, no object property assertion and no property
 * hierarchy: in the fragment HermiT entails none beyond the asserted ones. Asserted triples are left out.
 */
final class ClosureGraph {

  private static final Node EQUIVALENT_CLASS = OWL2.equivalentClass.asNode();

  private ClosureGraph() {}

  /**
   * @param individualIris the individuals asked for; null: every named individual of {@code sig}
   * @param asserted the knowledge base's triples
   * @param known the caller's triples (may be null), left out too
   */
  static Graph of(Signature sig, ClassClosure closure, ReasonerSettings settings, Collection<String> individualIris,
      Graph asserted, Graph known) {
    Graph out = Graphs.newGraph();
    for (Node a : individuals(sig, individualIris)) {
      Set<Node> types = sig.types.get(a);
      if (types == null) {
        continue;
      }
      for (Node c : types) {
        for (Node d : closure.reachable(c)) {
          add(out, Triple.create(a, Vocabulary.TYPE, d), asserted, known);
        }
      }
    }
    if (settings.classHierarchy()) {
      for (Map.Entry<Node, java.util.EnumSet<Kind>> e : sig.kinds.entrySet()) {
        if (!e.getValue().contains(Kind.CLASS)) {
          continue;
        }
        Node c = e.getKey();
        for (Node d : closure.reachable(c)) {
          if (d.equals(c)) {
            continue;
          }
          Node p = closure.equivalent(c, d) ? EQUIVALENT_CLASS : RDFS.subClassOf.asNode();
          add(out, Triple.create(c, p, d), asserted, known);
        }
      }
    }
    return out;
  }

  private static List<Node> individuals(Signature sig, Collection<String> iris) {
    if (iris == null) {
      return new ArrayList<>(sig.types.keySet());
    }
    List<Node> out = new ArrayList<>(iris.size());
    iris.forEach(i -> out.add(NodeFactory.createURI(i)));
    return out;
  }

  private static void add(Graph out, Triple t, Graph asserted, Graph known) {
    if (!asserted.contains(t) && (known == null || !known.contains(t))) {
      out.add(t);
    }
  }
}
