package org.pddls.reasoning.owl;

import java.nio.file.Path;
import java.nio.file.Paths;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.RDF;

/** The paper's stacking example (ontologies/examples/stacking.ttl) and its IRIs. */
public final class Stacking {
  public static final String ST = "http://example.org/stacking#";

  private Stacking() {}

  public static Path ontology() {
    String fixtures = System.getProperty("pddls.fixtures");
    Path root = fixtures != null ? Paths.get(fixtures).getParent().getParent().getParent() : Paths.get("..");
    return root.resolve("ontologies/examples/stacking.ttl");
  }

  public static Triple cannot(String x, String y) {
    return Triple.create(iri(x), NodeFactory.createURI(ST + "cannotBeOnTopOf"), iri(y));
  }

  public static Triple type(String x, String c) {
    return Triple.create(iri(x), RDF.type.asNode(), iri(c));
  }

  public static org.apache.jena.graph.Node iri(String local) {
    return NodeFactory.createURI(ST + local);
  }
}
