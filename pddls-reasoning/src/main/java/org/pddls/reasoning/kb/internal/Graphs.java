package org.pddls.reasoning.kb.internal;

import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphMemFactory;

/**
 * The in-memory graph every knowledge graph is stored in: {@code GraphMem2Basic}. A trial reported Jena 5's
 * default ({@code GraphMem2Fast}) taking 111 s for 400k triples with sequentially numbered IRIs against
 * 4.7 s for 1M with {@code GraphMem2Basic}. {@code GraphStoreTimingTest} (peg0..pegN, 2 cores) did not
 * reproduce the collapse: 400k adds 2.8 s (Basic) vs 1.9 s (Fast). Basic is kept as the guard against the
 * reported pathological case at a measured constant cost of about 1.5x on adds; one place to change.
 */
public final class Graphs {
  private Graphs() {}

  public static Graph newGraph() {
    return GraphMemFactory.createGraphMem2Basic();
  }
}
