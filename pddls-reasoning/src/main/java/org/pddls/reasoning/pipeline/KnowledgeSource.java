package org.pddls.reasoning.pipeline;

import java.util.Objects;
import org.apache.jena.graph.Graph;

/**
 * Asserted knowledge and the name provenance gives it (a file name, a URL, "problem"): the caller names
 * sources, the pipeline records which sources asserted each triple.
 */
public record KnowledgeSource(String name, Graph graph) {
  public KnowledgeSource {
    Objects.requireNonNull(name, "name");
    Objects.requireNonNull(graph, "graph");
  }
}
