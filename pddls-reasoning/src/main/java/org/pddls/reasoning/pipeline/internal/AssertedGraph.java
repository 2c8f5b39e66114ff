package org.pddls.reasoning.pipeline.internal;

import java.util.List;
import java.util.Objects;
import org.apache.jena.graph.Graph;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeSource;

/**
 * Asserted knowledge and the name provenance gives it (a file name, a URL, "problem"): the caller names
 * sources, the pipeline records which sources asserted each triple.
 *
 * <p>Not the same thing as {@link KnowledgeSource}, which describes a document that
 * was read (file, format, import); this one is any named graph the pipeline starts from, e.g. a problem's
 * facts, which come from no knowledge file. {@link #of(KnowledgeBase)} turns a knowledge base into these,
 * one per document, so that "asserted in FILE" is exactly {@link KnowledgeBase#sourcesOf}, each with its
 * document, where positions for diagnostics are found.
 */
public record AssertedGraph(String name, Graph graph, KnowledgeSource document) {
  public AssertedGraph {
    Objects.requireNonNull(name, "name");
    Objects.requireNonNull(graph, "graph");
  }

  /** A graph read from no document of the knowledge (a problem's facts, the caller's graphs). */
  public AssertedGraph(String name, Graph graph) {
    this(name, graph, null);
  }

  /** One source per document of {@code kb} (the files added, then the imports), named as the kb names them. */
  public static List<AssertedGraph> of(KnowledgeBase kb) {
    return kb.sources().stream().map(s -> new AssertedGraph(s.name(), kb.graphOf(s), s)).toList();
  }
}
