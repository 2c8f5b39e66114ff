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
 * nothing is written. All of it is one change ({@link ChangeWriter}): new domain versions, replaced ones (same
 * name and publisher, other content: version + 1), knowledge graphs; identical content is left as it is.
 */
public final class AddOperation {

  private record DomainInput(Path file, String text, Domain domain, LinkedNames names, String sha) {}

  private record KnowledgeInput(Path file, String sha, Graph graph) {}

  /** What the duplicate check needs of a domain read, kept instead of the domain itself. */
  private record DomainKey(Path file, String name, String publisher) {}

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
    List<KnowledgeEntry> knowledgeThere = CatalogQueries.knowledge(store);
    Written written = new Written(CatalogQueries.domains(store, false));
    List<DomainKey> domains = new ArrayList<>();
    List<KnowledgeInput> knowledge = new ArrayList<>();
    Map<String, Path> seen = new HashMap<>();
    // Each domain goes to the store as soon as it is read and checked, while the next one is read (TDB2: on the
    // writer thread, in the one write transaction); the first error stops the writing, the reading goes on so
    // that every bad file is reported, and the change is abandoned: nothing of it stays.
    try (ChangeWriter change = store.beginChange()) {
      for (Path file : files) {
        try {
          byte[] bytes = Files.readAllBytes(file);
          String text = Documents.utf8(bytes, file.toString());
          if (Documents.isPddlDocument(file.getFileName().toString(), text)) {
            DomainInput d = readDomain(file, text, Iris.sha256(bytes), collecting);
            if (d != null) {
              String publisher = publisher(d, publisherOverride);
              domains.add(new DomainKey(file, d.domain().name(), publisher));
              boolean first = seen.putIfAbsent(key(d.domain().name(), publisher), file) == null;
              if (first && errors.isEmpty()) {
                written.domain(d, publisher, change);
              }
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
      checkDuplicates(domains, collecting);
      if (!errors.isEmpty()) {
        throw new InputException(errors);
      }
      if (!knowledge.isEmpty()) {
        checkConsistent(knowledgeThere, knowledge, handler);
      }
      written.knowledge(knowledgeThere, knowledge, publisherOverride, change);
      change.commit();
    }
    return written.result();
  }

  private static String key(String domainName, String publisher) {
    return domainName.toLowerCase(Locale.ROOT) + " " + publisher;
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

  private void checkDuplicates(List<DomainKey> domains, ErrorHandler handler) {
    Map<String, Path> seen = new HashMap<>();
    for (DomainKey d : domains) {
      Path before = seen.putIfAbsent(key(d.name(), d.publisher()), d.file());
      if (before != null) {
        handler.report(error(d.file(), "repo-duplicate-domain",
            "domain " + d.name() + " of the same publisher is also given as " + before,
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

  /**
   * What the add writes, a piece per domain, and what it reports. A domain's piece deletes only the version it
   * replaces, which no earlier piece of the same add can have written (that one would have the same name and
   * publisher: a duplicate, refused), so writing piece by piece gives what deleting everything first would.
   */
  private static final class Written {
    private final Map<String, DomainEntry> existing = new LinkedHashMap<>();
    private final List<DomainEntry> added = new ArrayList<>();
    private final List<DomainEntry> replaced = new ArrayList<>();
    private final List<String> unchanged = new ArrayList<>();
    private final List<KnowledgeEntry> knowledgeWritten = new ArrayList<>();
    private long triples;

    Written(List<DomainEntry> domainsThere) {
      domainsThere.forEach(d -> existing.put(key(d.name(), d.publisher()), d));
    }

    void domain(DomainInput d, String publisher, ChangeWriter change) {
      DomainEntry before = existing.get(key(d.domain().name(), publisher));
      if (before != null && before.sha256().equals(d.sha())) {
        unchanged.add(d.file().toString());
        return;
      }
      ContentWrites writes = new ContentWrites();
      int version = 1;
      if (before != null) {
        writes.dropDomain(RepoVocabulary.uri(before.graph()));
        version = before.version() + 1;
      }
      DomainEntry entry = DomainContent.write(writes, d.domain(), d.names(), d.text(), d.sha(),
          d.file().getFileName().toString(), publisher, version);
      (before == null ? added : replaced).add(entry);
      triples += writes.triples();
      change.write(writes);
    }

    /** The knowledge files as one piece: every replaced graph deleted before any is inserted. */
    void knowledge(List<KnowledgeEntry> knowledgeThere, List<KnowledgeInput> knowledge, String publisherOverride,
        ChangeWriter change) {
      ContentWrites writes = new ContentWrites();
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
        triples += writes.triples();
        change.write(writes);
      }
    }

    AddResult result() {
      return new AddResult(added, replaced, unchanged, knowledgeWritten, triples);
    }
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
