package org.pddls.reasoning.kb.internal;

import org.pddls.core.diag.Deadline;
import org.pddls.reasoning.internal.DeepStack;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.OWL;
import org.apache.jena.vocabulary.RDF;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.kb.KnowledgeSettings;
import org.pddls.reasoning.kb.KnowledgeSource;

/**
 * Reads the caller's documents, then the import closure: every {@code owl:imports} IRI that no document
 * read so far declares as its ontology (or version) IRI is located and read, breadth first, each once.
 */
public final class KnowledgeLoader {

  /** One document read: what it is, and its triples (its own graph, for provenance). */
  public record Loaded(KnowledgeSource source, Graph graph) {}

  private final KnowledgeSettings settings;
  private final RdfReader rdf;
  /** Made on the first document in an OWL syntax: loading its class loads the OWL API's (RDF needs none). */
  private OwlApiReader owl;

  private final Deadline deadline;

  public KnowledgeLoader(KnowledgeSettings settings, Deadline deadline) {
    this.settings = settings;
    this.deadline = deadline;
    this.rdf = new RdfReader(settings, deadline);
  }

  private OwlApiReader owl() {
    if (owl == null) {
      owl = new OwlApiReader(settings, deadline);
    }
    return owl;
  }

  public List<Loaded> load(List<DocumentInput> inputs, DiagnosticCollector collector) {
    List<Loaded> loaded = new ArrayList<>();
    Set<String> ontologies = new HashSet<>();
    Map<String, String> wanted = new LinkedHashMap<>(); // import IRI -> the document that asked for it
    for (DocumentInput in : inputs) {
      if (deadline.expired()) {
        throw DeadlineInput.timedOut(in.name(), deadline);
      }
      read(in, collector).ifPresent(l -> record(l, loaded, ontologies, wanted));
    }
    if (!settings.followImports()) {
      return loaded;
    }
    ImportLocator locator = new ImportLocator(settings);
    Set<String> attempted = new HashSet<>();
    Deque<String> queue = new ArrayDeque<>(wanted.keySet());
    while (!queue.isEmpty()) {
      String iri = queue.removeFirst();
      if (ontologies.contains(iri) || !attempted.add(iri)) {
        continue;
      }
      ImportLocator.Located found = locator.locate(iri);
      if (found.input() == null) {
        collector.report(ImportLocator.refused(wanted.get(iri), iri, found.refusal()));
        continue;
      }
      int before = wanted.size();
      read(found.input(), collector).ifPresent(l -> record(l, loaded, ontologies, wanted));
      wanted.keySet().stream().skip(before).forEach(queue::addLast);
    }
    return loaded;
  }

  /**
   * The documents' triples in one graph, with their prefixes. In proportion to the knowledge: stops at the
   * deadline like the reading before it.
   */
  public Graph union(List<Loaded> loaded) {
    Graph union = Graphs.newGraph();
    for (Loaded l : loaded) {
      int[] copied = {0};
      l.graph().find().forEachRemaining(t -> {
        if ((++copied[0] & 4095) == 0 && deadline.expired()) {
          throw DeadlineInput.timedOut(l.source().name(), deadline);
        }
        union.add(t);
      });
      union.getPrefixMapping().setNsPrefixes(l.graph().getPrefixMapping());
    }
    return union;
  }

  private Optional<Loaded> read(DocumentInput in, DiagnosticCollector collector) {
    KnowledgeFormat format = in.format();
    if (format == null && in.file() != null) {
      format = KnowledgeFormat.byExtension(in.file().getFileName().toString()).orElse(null);
    }
    if (format == null) {
      format = FormatSniffer.sniff(in.content()).orElse(null);
    }
    if (format == null) {
      collector.report(
          Diagnostic.error(
              SourceSpan.at(in.name(), 1, 1),
              "unknown-format",
              "cannot tell the syntax of this file",
              "name it .ttl, .nt, .rdf, .jsonld, .ofn, .omn or .owx"));
      return Optional.empty();
    }
    Optional<Diagnostic> tooDeep = NestingDepth.check(in, format);
    if (tooDeep.isPresent()) {
      collector.report(tooDeep.get());
      return Optional.empty();
    }
    KnowledgeFormat f = format;
    // The OWL API recurses on nested class expressions (parsing, indexing, writing RDF): a deep stack. Its
    // parser reads through the deadline, but its RDF mapping and writer look at no clock: the reading is left
    // to end on its own at the deadline (its manager is its own).
    OwlApiReader reader = format.readByOwlApi() ? owl() : null;
    Graph g = reader != null
        ? DeepStack.call("reading " + format, in.name(), deadline, () -> DeadlineInput.timedOut(in.name(), deadline),
            () -> reader.read(in, f, collector))
        : rdf.read(in, format, collector);
    if (g == null) {
      return Optional.empty();
    }
    return Optional.of(
        new Loaded(new KnowledgeSource(in.name(), in.file(), format, in.importedAs(), g.size()), g));
  }

  private static void record(
      Loaded l, List<Loaded> loaded, Set<String> ontologies, Map<String, String> wanted) {
    loaded.add(l);
    Graph g = l.graph();
    g.find(Node.ANY, RDF.type.asNode(), OWL.Ontology.asNode())
        .forEachRemaining(t -> addIri(ontologies, t.getSubject()));
    g.find(Node.ANY, OWL.versionIRI.asNode(), Node.ANY).forEachRemaining(t -> addIri(ontologies, t.getObject()));
    g.find(Node.ANY, OWL.imports.asNode(), Node.ANY)
        .forEachRemaining(
            (Triple t) -> {
              if (t.getObject().isURI()) {
                wanted.putIfAbsent(t.getObject().getURI(), l.source().name());
              }
            });
  }

  private static void addIri(Set<String> into, Node n) {
    if (n.isURI()) {
      into.add(n.getURI());
    }
  }
}
