package org.pddls.reasoning.kb;

import org.pddls.core.diag.Deadline;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Triple;
import org.apache.jena.sparql.graph.GraphReadOnly;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.kb.internal.DocumentInput;
import org.pddls.reasoning.kb.internal.KnowledgeLoader;

/**
 * Asserted knowledge: the triples of every file added and of their import closure, merged, with the
 * document each triple came from. Immutable and safe to share between threads; the graphs it hands out are
 * read-only.
 *
 * <pre>{@code
 * KnowledgeBase kb = KnowledgeBase.builder()
 *     .settings(KnowledgeSettings.builder().catalog(Path.of("catalog-v001.xml")).build())
 *     .add(Path.of("stacking.ttl"))
 *     .build(handler);               // KnowledgeException with every syntax error, file:line:column
 * kb.graph();                        // the merge
 * kb.sourcesOf(triple);              // provenance: which documents assert it
 * }</pre>
 */
public final class KnowledgeBase {

  private static final org.slf4j.Logger LOG = org.slf4j.LoggerFactory.getLogger(KnowledgeBase.class);

  private final KnowledgeSettings settings;
  private final Graph union;
  private final Map<KnowledgeSource, Graph> bySource;

  private KnowledgeBase(KnowledgeSettings settings, Graph union, Map<KnowledgeSource, Graph> bySource) {
    this.settings = settings;
    this.union = new GraphReadOnly(union);
    this.bySource = bySource;
  }

  public static Builder builder() {
    return new Builder();
  }

  /** An empty knowledge base (no files): reasoning over a problem's facts alone still works. */
  public static KnowledgeBase empty() {
    return builder().build(ErrorHandler.silent());
  }

  public KnowledgeSettings settings() {
    return settings;
  }

  /** Every asserted triple, merged; read-only. */
  public Graph graph() {
    return union;
  }

  /** The documents read, the caller's first in the order added, then imports in the order found. */
  public List<KnowledgeSource> sources() {
    return List.copyOf(bySource.keySet());
  }

  /** The triples one document asserts; read-only. */
  public Graph graphOf(KnowledgeSource source) {
    Graph g = bySource.get(source);
    if (g == null) {
      throw new IllegalArgumentException("not a source of this knowledge base: " + source.name());
    }
    return new GraphReadOnly(g);
  }

  /**
   * The documents asserting a triple, empty when it is not asserted. A triple with blank nodes is found
   * only with the blank nodes of this knowledge base (they are not shared between documents).
   */
  public List<KnowledgeSource> sourcesOf(Triple triple) {
    List<KnowledgeSource> out = new ArrayList<>(1);
    for (Map.Entry<KnowledgeSource, Graph> e : bySource.entrySet()) {
      if (e.getValue().contains(triple)) {
        out.add(e.getKey());
      }
    }
    return out;
  }

  /** Collects the documents of a knowledge base; not thread-safe, reusable after {@link #build}. */
  public static final class Builder {
    private KnowledgeSettings settings = KnowledgeSettings.DEFAULT;
    private final List<Object> documents = new ArrayList<>();
    private Deadline deadline = Deadline.NONE;

    private Builder() {}

    /**
     * The run's deadline: reading stops once it has passed, with a {@link
     * org.pddls.reasoning.owl.ReasoningTimeoutException} ({@code reasoning-timeout}); {@link Deadline#NONE}
     * by default.
     */
    public Builder deadline(Deadline value) {
      this.deadline = Objects.requireNonNull(value, "deadline");
      return this;
    }

    public Builder settings(KnowledgeSettings value) {
      this.settings = Objects.requireNonNull(value, "settings");
      return this;
    }

    /** A file; its syntax from its extension, else from its content. */
    public Builder add(Path file) {
      documents.add(Objects.requireNonNull(file, "file"));
      return this;
    }

    public Builder addAll(List<Path> files) {
      files.forEach(this::add);
      return this;
    }

    /**
     * Text given in code (tests, a problem's embedded knowledge).
     *
     * @param name how diagnostics name it
     * @param format its syntax, or null to tell it from the content
     * @param base the base IRI of relative IRIs, or null for {@code urn:pddls:kb:NAME}
     */
    public Builder add(String name, String text, KnowledgeFormat format, String base) {
      documents.add(
          new DocumentInput(
              name,
              null,
              text.getBytes(StandardCharsets.UTF_8),
              format,
              base == null ? "urn:pddls:kb:" + name.replaceAll("[^A-Za-z0-9._-]", "_") : base,
              ""));
      return this;
    }

    /**
     * Reads every document and its imports, reporting every problem found in the pass to {@code handler}.
     *
     * @throws KnowledgeException if any document could not be read (after reading all of them)
     */
    public KnowledgeBase build(ErrorHandler handler) {
      long start = System.nanoTime();
      DiagnosticCollector collector =
          new DiagnosticCollector(handler, settings.maxErrors(), KnowledgeException::new);
      List<DocumentInput> inputs = new ArrayList<>();
      for (Object d : documents) {
        if (d instanceof DocumentInput in) {
          inputs.add(in);
        } else {
          Path file = (Path) d;
          try {
            inputs.add(new DocumentInput(file.toString(), file, Files.readAllBytes(file), null,
                file.toAbsolutePath().toUri().toString(), ""));
          } catch (IOException e) {
            collector.report(
                Diagnostic.error(SourceSpan.at(file.toString(), 0, 0), "unreadable-file",
                    "cannot read the file: " + e.getMessage(), "check the path"));
          }
        }
      }
      KnowledgeLoader loader = new KnowledgeLoader(settings, deadline);
      List<KnowledgeLoader.Loaded> loaded = loader.load(inputs, collector);
      collector.throwIfErrors();
      Graph union = loader.union(loaded);
      Map<KnowledgeSource, Graph> bySource = new LinkedHashMap<>();
      for (KnowledgeLoader.Loaded l : loaded) {
        bySource.put(l.source(), l.graph());
      }
      LOG.debug("knowledge: {} triples from {} documents in {} ms", union.size(), loaded.size(),
          (System.nanoTime() - start) / 1_000_000);
      return new KnowledgeBase(settings, union, Collections.unmodifiableMap(bySource));
    }
  }
}
