package org.pddls.reasoning.pipeline.internal;

import java.util.List;
import java.util.Objects;
import org.apache.jena.graph.Graph;
import org.pddls.reasoning.kb.KnowledgeBase;

/**
 * Asserted knowledge and the name provenance gives it (a file name, a URL, "problem"): the caller names
 * sources, the pipeline records which sources asserted each triple.
 *
 * <p>Not the same thing as {@link org.pddls.reasoning.kb.KnowledgeSource}, which describes a document that
 * was read (file, format, import); this one is any named graph the pipeline starts from, e.g. a problem's
 * facts, which come from no knowledge file. {@link #of(KnowledgeBase)} turns a knowledge base into these,
 * one per document, so that "asserted in FILE" is exactly {@link KnowledgeBase#sourcesOf}.
 */
public record AssertedGraph(String name, Graph graph) {
  public AssertedGraph {
    Objects.requireNonNull(name, "name");
    Objects.requireNonNull(graph, "graph");
  }

  /** One source per document of {@code kb} (the files added, then the imports), named as the kb names them. */
  public static List<AssertedGraph> of(KnowledgeBase kb) {
    return kb.sources().stream().map(s -> new AssertedGraph(s.name(), kb.graphOf(s))).toList();
  }
}
