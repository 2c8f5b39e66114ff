package org.pddls.reasoning.pipeline.internal;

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

  /**
   * Whether {@link #infer} of {@code data} may give a triple that {@code data} lacks, knowing that {@code data}
   * holds all that the previous call inferred and that {@code added} are the triples the pipeline added since
   * (all in {@code data}). False lets the pipeline skip a call that would add nothing. Default: true.
   */
  default boolean mayInferMore(Graph data, java.util.Collection<org.apache.jena.graph.Triple> added) {
    return true;
  }

  /** How provenance names this reasoner, e.g. {@code HermiT}, {@code Jena OWL micro}. */
  default String name() {
    return "OWL";
  }
}
