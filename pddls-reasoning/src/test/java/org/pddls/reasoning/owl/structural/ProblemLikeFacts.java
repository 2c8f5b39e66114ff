package org.pddls.reasoning.owl.structural;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.OWL2;
import org.apache.jena.vocabulary.RDF;
import org.pddls.reasoning.kb.internal.Graphs;

/**
 * Extra facts shaped like a problem's (PddlTriples: objects declared owl:NamedIndividual and typed with the
 * knowledge's classes, binary facts with its predicates), over new objects and the knowledge's own
 * individuals: what a resolution sends with each call.
 */
final class ProblemLikeFacts {

  private ProblemLikeFacts() {}

  static Graph of(Graph kb) {
    Set<String> classes = new TreeSet<>();
    Set<String> predicates = new TreeSet<>();
    Set<String> individuals = new TreeSet<>();
    kb.find().forEachRemaining(t -> {
      if (!t.getSubject().isURI()) {
        return;
      }
      if (t.getPredicate().equals(RDF.type.asNode())) {
        if (t.getObject().isURI() && !t.getObject().getURI().startsWith(OWL2.getURI())
            && !t.getObject().getURI().startsWith(RDF.getURI())
            && !t.getObject().getURI().startsWith("http://www.w3.org/2000/01/rdf-schema#")) {
          classes.add(t.getObject().getURI());
          individuals.add(t.getSubject().getURI());
        }
      } else if (t.getObject().isURI() && !t.getPredicate().getURI().startsWith("http://www.w3.org/")) {
        predicates.add(t.getPredicate().getURI());
      }
    });
    Graph out = Graphs.newGraph();
    List<Node> objects = new ArrayList<>();
    int i = 0;
    for (String c : first(classes, 4)) {
      Node o = NodeFactory.createURI("urn:pddls:test:object" + i++);
      objects.add(o);
      out.add(Triple.create(o, RDF.type.asNode(), OWL2.NamedIndividual.asNode()));
      out.add(Triple.create(o, RDF.type.asNode(), NodeFactory.createURI(c)));
    }
    first(individuals, 2).forEach(x -> objects.add(NodeFactory.createURI(x)));
    for (String p : first(predicates, 3)) {
      for (int k = 0; k + 1 < objects.size(); k += 2) {
        out.add(Triple.create(objects.get(k), NodeFactory.createURI(p), objects.get(k + 1)));
      }
    }
    return out;
  }

  private static List<String> first(Set<String> all, int n) {
    return all.stream().limit(n).toList();
  }
}
