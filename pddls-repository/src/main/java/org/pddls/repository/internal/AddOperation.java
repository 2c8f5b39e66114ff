package org.pddls.repository.internal;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.pddls.core.check.CheckSettings;
import org.pddls.core.check.ModelChecker;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.diag.Severity;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.SourceSpan;
import org.pddls.jena.context.ContextResolver;
import org.pddls.jena.context.LinkedNames;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.kb.KnowledgeSettings;
import org.pddls.reasoning.kb.KnowledgeSource;
import org.pddls.reasoning.owl.OwlReasoner;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.pddls.repository.AddResult;
import org.pddls.repository.DomainEntry;
import org.pddls.repository.KnowledgeEntry;

/**
 * {@code repo add}: every file read and checked first (domains parsed, checked and their contexts resolved;
 * knowledge parsed, and the repository's knowledge with it proved consistent by HermiT); one bad file and
 * nothing is written. Then one update request: new domain versions, replaced ones (same name and publisher,
 * other content: version + 1), knowledge graphs; identical content is left as it is.
 */
public final class AddOperation {

  private record DomainInput(Path file, String text, Domain domain, LinkedNames names, String sha) {}

  private record KnowledgeInput(Path file, String sha, Graph graph) {}

  private final Store store;
  private final ContextResolver contexts;
  private final KnowledgeSettings knowledgeSettings;
  private final ReasonerSettings reasonerSettings;

  public AddOperation(Store store, ContextResolver contexts, KnowledgeSettings knowledgeSettings,
      ReasonerSettings reasonerSettings) {
    this.store = store;
    this.contexts = contexts;
    this.knowledgeSettings = knowledgeSettings;
    this.reasonerSettings = reasonerSettings;
  }

  public AddResult add(List<Path> files, String publisherOverride, ErrorHandler handler) {
    List<Diagnostic> errors = new ArrayList<>();
    ErrorHandler collecting = d -> {
      handler.report(d);
      if (d.severity() != Severity.WARNING) {
        errors.add(d);
      }
    };
    List<DomainInput> domains = new ArrayList<>();
    List<KnowledgeInput> knowledge = new ArrayList<>();
    for (Path file : files) {
      try {
        byte[] bytes = Files.readAllBytes(file);
        String text = Documents.utf8(bytes, file.toString());
        if (Documents.isPddlDocument(file.getFileName().toString(), text)) {
          DomainInput d = readDomain(file, text, Iris.sha256(bytes), collecting);
          if (d != null) {
            domains.add(d);
          }
        } else {
          KnowledgeInput k = readKnowledge(file, Iris.sha256(bytes), collecting);
          if (k != null) {
            knowledge.add(k);
          }
        }
      } catch (IOException e) {
        collecting.report(error(file, "cannot-read", "cannot read the file: " + e.getMessage(), "check the path"));
      } catch (InputException e) {
        e.diagnostics().forEach(collecting::report);
      }
    }
    checkDuplicates(domains, publisherOverride, collecting);
    if (!errors.isEmpty()) {
      throw new InputException(errors);
    }
    List<KnowledgeEntry> knowledgeThere = CatalogQueries.knowledge(store);
    if (!knowledge.isEmpty()) {
      checkConsistent(knowledgeThere, knowledge, handler);
    }
    return write(CatalogQueries.domains(store, false), knowledgeThere, domains, knowledge, publisherOverride);
  }

  private DomainInput readDomain(Path file, String text, String sha, ErrorHandler handler) {
    PddlDocument doc = Documents.read(text, file.toString(), handler);
    if (!(doc instanceof Domain domain)) {
      handler.report(error(file, "repo-not-a-domain", "is a problem; a repository holds domains and knowledge",
          "give the problem to pddls resolve --repo or pddls plan --repo"));
      return null;
    }
    DiagnosticsCount count = new DiagnosticsCount(handler);
    ModelChecker.create(CheckSettings.LENIENT).check(domain, count);
    LinkedNames names = contexts.resolve(domain, count);
    return count.errors > 0 ? null : new DomainInput(file, text, domain, names, sha);
  }

  private KnowledgeInput readKnowledge(Path file, String sha, ErrorHandler handler) {
    if (KnowledgeFormat.byExtension(file.getFileName().toString()).isEmpty()
        && !file.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".owl")) {
      handler.report(error(file, "repo-unknown-file", "is neither a domain nor a knowledge file",
          "domains: .pddls .pddl .json .jsonld; knowledge: .ttl .nt .rdf .owl .jsonld .ofn .omn .owx"));
      return null;
    }
    KnowledgeBase kb = KnowledgeBase.builder().settings(knowledgeSettings).add(file).build(handler);
    KnowledgeSource own = kb.sources().get(0);
    return new KnowledgeInput(file, sha, kb.graphOf(own));
  }

  private void checkDuplicates(List<DomainInput> domains, String publisherOverride, ErrorHandler handler) {
    Map<String, Path> seen = new HashMap<>();
    for (DomainInput d : domains) {
      String key = d.domain().name().toLowerCase(Locale.ROOT) + " " + publisher(d, publisherOverride);
      Path before = seen.putIfAbsent(key, d.file());
      if (before != null) {
        handler.report(error(d.file(), "repo-duplicate-domain",
            "domain " + d.domain().name() + " of the same publisher is also given as " + before,
            "give one version of a domain per add"));
      }
    }
  }

  /** The repository's knowledge with the new files: an inconsistent whole is refused before writing. */
  private void checkConsistent(List<KnowledgeEntry> there, List<KnowledgeInput> knowledge, ErrorHandler handler) {
    KnowledgeBase.Builder all = KnowledgeBase.builder().settings(knowledgeSettings);
    for (KnowledgeEntry k : there) {
      if (knowledge.stream().noneMatch(n -> n.sha().equals(k.sha256()))) {
        all.add(k.fileName(), Graphs.toNTriples(store.graph(RepoVocabulary.uri(k.graph()))),
            KnowledgeFormat.N_TRIPLES, null);
      }
    }
    knowledge.forEach(k -> all.add(k.file()));
    KnowledgeBase kb = all.build(handler);
    OwlReasoner.create(reasonerSettings).prepare(kb, handler);
  }

  private AddResult write(List<DomainEntry> domainsThere, List<KnowledgeEntry> knowledgeThere,
      List<DomainInput> domains, List<KnowledgeInput> knowledge,
      String publisherOverride) {
    Map<String, DomainEntry> existing = new LinkedHashMap<>();
    domainsThere.forEach(d -> existing.put(d.name().toLowerCase(Locale.ROOT) + " " + d.publisher(), d));
    ContentWrites writes = new ContentWrites();
    List<DomainEntry> added = new ArrayList<>();
    List<DomainEntry> replaced = new ArrayList<>();
    List<String> unchanged = new ArrayList<>();
    for (DomainInput d : domains) {
      String publisher = publisher(d, publisherOverride);
      DomainEntry before = existing.get(d.domain().name().toLowerCase(Locale.ROOT) + " " + publisher);
      if (before != null && before.sha256().equals(d.sha())) {
        unchanged.add(d.file().toString());
        continue;
      }
      int version = 1;
      if (before != null) {
        writes.dropDomain(RepoVocabulary.uri(before.graph()));
        version = before.version() + 1;
      }
      DomainEntry entry = DomainContent.write(writes, d.domain(), d.names(), d.text(), d.sha(),
          d.file().getFileName().toString(), publisher, version);
      (before == null ? added : replaced).add(entry);
    }
    List<KnowledgeEntry> knowledgeWritten = new ArrayList<>();
    Map<String, KnowledgeEntry> existingKnowledge = new HashMap<>();
    knowledgeThere.forEach(k -> existingKnowledge.put(k.fileName() + " " + k.publisher(), k));
    for (KnowledgeInput k : knowledge) {
      String publisher = publisherOverride != null ? publisherOverride : RepoVocabulary.UNKNOWN_PUBLISHER;
      String fileName = k.file().getFileName().toString();
      KnowledgeEntry before = existingKnowledge.get(fileName + " " + publisher);
      if (before != null && before.sha256().equals(k.sha())) {
        unchanged.add(k.file().toString());
        continue;
      }
      if (before != null) {
        writes.dropKnowledge(RepoVocabulary.uri(before.graph()));
      }
      Node g = RepoVocabulary.knowledgeGraph(k.sha());
      writes.insertGraph(g, k.graph());
      writes.catalog(g, ContentWrites.type(), RepoVocabulary.KNOWLEDGE_GRAPH);
      writes.catalog(g, RepoVocabulary.FILE_NAME, ContentWrites.literal(fileName));
      writes.catalog(g, RepoVocabulary.PUBLISHER, RepoVocabulary.uri(publisher));
      writes.catalog(g, RepoVocabulary.SHA256, ContentWrites.literal(k.sha()));
      writes.catalog(g, RepoVocabulary.TRIPLE_COUNT, ContentWrites.integer(k.graph().size()));
      knowledgeWritten.add(new KnowledgeEntry(g.getURI(), fileName, publisher, k.sha(), k.graph().size()));
    }
    if (!writes.isEmpty()) {
      store.apply(writes);
    }
    return new AddResult(added, replaced, unchanged, knowledgeWritten, writes.triples());
  }

  private static String publisher(DomainInput d, String publisherOverride) {
    if (publisherOverride != null) {
      return publisherOverride;
    }
    String iri = new DomainAnalysis(d.domain(), d.names()).domainIri();
    return iri == null ? RepoVocabulary.UNKNOWN_PUBLISHER : Iris.namespace(iri);
  }

  private static Diagnostic error(Path file, String code, String message, String hint) {
    return Diagnostic.error(new SourceSpan(file.toString(), 0, 0, 0, 0), code, message, hint);
  }

  /** Passes diagnostics on and counts the errors among them. */
  private static final class DiagnosticsCount implements ErrorHandler {
    private final ErrorHandler next;
    int errors;

    DiagnosticsCount(ErrorHandler next) {
      this.next = next;
    }

    @Override
    public void report(Diagnostic d) {
      if (d.severity() != Severity.WARNING) {
        errors++;
      }
      next.report(d);
    }
  }
}
