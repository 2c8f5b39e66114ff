package org.pddls.reasoning.kb.internal;

import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphMemFactory;

/**
 * The in-memory graph every knowledge graph is stored in. {@code GraphMem2Basic}, not Jena 5's default
 * {@code GraphMem2Fast}: measured by {@code GraphStoreTimingTest} (sequentially numbered IRIs, as generated
 * scenes have) — see the module README for the figures.
 */
public final class Graphs {
  private Graphs() {}

  public static Graph newGraph() {
    return GraphMemFactory.createGraphMem2Basic();
  }
}
