package org.pddls.bench.timing;

import java.util.function.Supplier;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphMemFactory;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** Prints (does not assert) how fast Jena's in-memory graphs take sequentially numbered IRIs. */
@Tag("slow")
class GraphStoreTimingTest {

  @Test
  void sequentialIrisSmall() {
    compare(100_000);
  }

  @Test
  @Tag("slow")
  void sequentialIrisLarge() {
    compare(400_000);
  }

  private static void compare(int n) {
    time("GraphMem2Basic", n, GraphMemFactory::createGraphMem2Basic);
    time("default (GraphMem2Fast)", n, GraphMemFactory::createDefaultGraph);
  }

  private static void time(String name, int n, Supplier<Graph> factory) {
    Graph g = factory.get();
    long start = System.nanoTime();
    for (int i = 0; i < n; i++) {
      g.add(Triple.create(
          NodeFactory.createURI("http://example.org/scene#peg" + i),
          NodeFactory.createURI("http://example.org/scene#in"),
          NodeFactory.createURI("http://example.org/scene#hole" + i)));
    }
    long added = System.nanoTime();
    long found = 0;
    for (int i = 0; i < n; i += 10) {
      found += g.find(NodeFactory.createURI("http://example.org/scene#peg" + i), null, null).toList().size();
    }
    System.out.printf("[graph-store] %s: %d triples added in %d ms, %d lookups in %d ms%n",
        name, n, (added - start) / 1_000_000, found, (System.nanoTime() - added) / 1_000_000);
  }
}
