package org.pddls.reasoning.kb;

import java.nio.file.Path;
import java.nio.file.Paths;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.RDF;

/** Where this package's fixtures are, and the triple they all assert. */
final class KbFixtures {
  static final String EX = "http://example.org/kb#";
  static final Triple A_IS_C = Triple.create(uri(EX + "a"), RDF.type.asNode(), uri(EX + "C"));

  private KbFixtures() {}

  static Path file(String relative) {
    return Paths.get("src/test/resources/kb").resolve(relative);
  }

  static Node uri(String iri) {
    return NodeFactory.createURI(iri);
  }
}
