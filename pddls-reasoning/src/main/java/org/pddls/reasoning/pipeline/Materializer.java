package org.pddls.reasoning.pipeline;

import org.apache.jena.graph.Graph;

/**
 * The OWL step {@code ·^I_OWL} of the pipeline: what a reasoner infers from a graph. The HermiT reasoner of
 * {@code org.pddls.reasoning.owl} is meant to be plugged in here; {@link Materializers} has light-weight
 * Jena rule reasoners for tests and small knowledge bases.
 */
@FunctionalInterface
public interface Materializer {

  /**
   * The triples inferred from {@code data}. May include triples of {@code data} itself (the pipeline keeps
   * only the new ones); must not change {@code data}.
   */
  Graph infer(Graph data);

  /** How provenance names this reasoner, e.g. {@code HermiT}, {@code Jena OWL micro}. */
  default String name() {
    return "OWL";
  }
}
