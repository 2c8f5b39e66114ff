package org.pddls.reasoning.kb.internal;

import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphMemFactory;

/**
 * The in-memory graph every knowledge graph is stored in: {@code GraphMem2Basic}. Jena 5's default
 * ({@code GraphMem2Fast}) hashes triples by the raw {@code Triple.hashCode}, which collapses on triples
 * between sequentially numbered IRIs; Basic is the guard against that case, at a constant cost on adds
 * ({@code GraphStoreTimingTest} in pddls-bench prints both); one place to change.
 */
public final class Graphs {
  private Graphs() {}

  public static Graph newGraph() {
    return GraphMemFactory.createGraphMem2Basic();
  }
}
