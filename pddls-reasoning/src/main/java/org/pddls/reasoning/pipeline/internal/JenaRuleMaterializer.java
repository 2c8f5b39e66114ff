package org.pddls.reasoning.pipeline.internal;

import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.reasoner.InfGraph;
import org.apache.jena.reasoner.Reasoner;
import org.pddls.reasoning.kb.internal.Graphs;

/**
 * A {@link Materializer} over one of Jena's rule reasoners. Triples about the RDF, RDFS, OWL and XSD
 * vocabularies themselves (axiomatic triples such as {@code rdf:type a rdf:Property}) are left out: they say
 * nothing about the knowledge and would only crowd the provenance.
 */
public final class JenaRuleMaterializer implements Materializer {

  private static final Set<String> VOCABULARIES = Set.of(
      "http://www.w3.org/1999/02/22-rdf-syntax-ns#", "http://www.w3.org/2000/01/rdf-schema#",
      "http://www.w3.org/2002/07/owl#", "http://www.w3.org/2001/XMLSchema#");

  private final Reasoner reasoner;
  private final String name;

  public JenaRuleMaterializer(Reasoner reasoner, String name) {
    this.reasoner = reasoner;
    this.name = name;
  }

  @Override
  public Graph infer(Graph data) {
    InfGraph inf = reasoner.bind(data);
    Graph out = Graphs.newGraph(); // not GraphMem2Fast: see PipelineRun
    inf.find().forEach(t -> {
      if (!isVocabulary(t.getSubject()) && !data.contains(t)) {
        out.add(t);
      }
    });
    // Not inf.close(): that closes the data graph too.
    return out;
  }

  private static boolean isVocabulary(Node n) {
    return n.isURI() && VOCABULARIES.contains(n.getNameSpace());
  }

  @Override
  public String name() {
    return name;
  }
}
