package org.pddls.reasoning.cp;

import java.nio.file.Files;
import java.nio.file.Path;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphMemFactory;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.riot.RDFDataMgr;
import org.junit.jupiter.api.Assumptions;

/** Where the test knowledge is, and loading it (tests of cp and pipeline). */
public final class TestKnowledge {

  public static final String SHAPES = "uri:cril/shapes#";
  public static final String INSERTABLE = "uri:cril/action/insertable";
  public static final Path PEER = Path.of(System.getProperty("pddls.peer", "../../shared/peer/ibm-pddls-demo2"));

  private TestKnowledge() {}

  /** The repository root, from the shared fixtures folder the parent pom passes ({root}/src/test/resources). */
  public static Path root() {
    String fixtures = System.getProperty("pddls.fixtures");
    Path p = fixtures != null ? Path.of(fixtures).resolve("../../..") : Path.of("..");
    return p.toAbsolutePath().normalize();
  }

  public static Path example(String name) {
    return root().resolve("ontologies/examples").resolve(name);
  }

  public static Path resource(String name) {
    return Path.of("src/test/resources").resolve(name).toAbsolutePath();
  }

  public static Path peer(String name) {
    Path p = PEER.resolve(name);
    Assumptions.assumeTrue(Files.isReadable(p), "IBM's demo2 data is absent: " + p);
    return p;
  }

  public static Graph load(Path... files) {
    Graph g = GraphMemFactory.createDefaultGraph();
    for (Path f : files) {
      RDFDataMgr.read(g, f.toString());
    }
    return g;
  }

  public static Graph turtle(String text) {
    Graph g = GraphMemFactory.createDefaultGraph();
    RDFDataMgr.read(g, new java.io.StringReader(text), null, org.apache.jena.riot.Lang.TURTLE);
    return g;
  }

  public static Node iri(String iri) {
    return NodeFactory.createURI(iri);
  }

  public static Node demo2(String local) {
    return iri("uri:cril/demo2/" + local);
  }
}
