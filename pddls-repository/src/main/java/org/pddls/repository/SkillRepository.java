package org.pddls.repository;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.query.Query;
import org.apache.jena.query.QueryFactory;
import org.apache.jena.sparql.core.DatasetGraph;
import org.apache.jena.sparql.engine.binding.Binding;
import org.apache.jena.sparql.graph.GraphFactory;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Action;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.write.PddlWriter;
import org.pddls.core.write.WriterSettings;
import org.pddls.jena.context.ContextResolver;
import org.pddls.jena.context.ContextSettings;
import org.pddls.reasoning.kb.KnowledgeSettings;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.pddls.repository.internal.AddOperation;
import org.pddls.repository.internal.CatalogQueries;
import org.pddls.repository.internal.CatalogReads;
import org.pddls.repository.internal.CatalogSnapshot;
import org.pddls.repository.internal.ContentWrites;
import org.pddls.repository.internal.Documents;
import org.pddls.repository.internal.Graphs;
import org.pddls.repository.internal.Iris;
import org.pddls.repository.internal.QueryOperation;
import org.pddls.repository.internal.RepoVocabulary;
import org.pddls.repository.internal.Store;

/**
 * A skill repository: vendors' PDDLS domains (one named graph per domain version, with its text and SHA-256),
 * a catalog graph of their skills by IRI, and knowledge files each in a named graph, in an RDF store reached
 * through Jena's {@code RDFLink}: an embedded TDB2 dataset in a folder ({@link #open}) or a SPARQL 1.1 endpoint
 * with the Graph Store Protocol ({@link #connect}). The same code runs on both.
 *
 * <p>Every change is one transaction: an {@link #add} of many files, or a {@link #remove}, is all there or not
 * at all, also when the process is killed. Concurrent readers are safe; writes are serialized by the store
 * (TDB2's single writer). A folder another process holds is refused with a {@link RepositoryException} naming
 * it and the holder. Close it when done (a TDB2 folder stays locked by this process until then).
 *
 * <pre>{@code
 * try (SkillRepository repo = SkillRepository.open(Path.of("skills"))) {
 *   repo.add(List.of(Path.of("arm.pddls"), Path.of("alignment.ttl")), null, handler);
 *   PlanQueryResult r = PlanQuery.builder(repo).problem(problem).build().run(handler);
 * }
 * }</pre>
 */
public final class SkillRepository implements AutoCloseable {

  private static final Query DOMAIN_TEXT = QueryFactory.create(
      RepoVocabulary.SPARQL_PREFIXES + "SELECT ?text WHERE { GRAPH ?g { ?g pddls:sourceText ?text } }");

  private final Store store;
  private final ContextResolver contexts;
  private final KnowledgeSettings knowledgeSettings;
  private final ReasonerSettings reasonerSettings;
  private volatile CatalogSnapshot snapshot;
  /** Domains read back from their text, by graph IRI: a graph's content never changes (its IRI is its hash). */
  private final Map<String, Domain> parsedDomains = java.util.Collections.synchronizedMap(
      new java.util.LinkedHashMap<>(16, 0.75f, true) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<String, Domain> eldest) {
          return size() > 256;
        }
      });

  private SkillRepository(Store store, RepositorySettings settings) {
    this.store = store;
    this.contexts = ContextResolver.create(settings.contexts());
    this.knowledgeSettings = settings.knowledge();
    this.reasonerSettings = settings.reasoner();
  }

  /** Opens the embedded TDB2 repository in {@code folder}, creating it if missing. */
  public static SkillRepository open(Path folder) {
    return open(folder, RepositorySettings.DEFAULT);
  }

  public static SkillRepository open(Path folder, RepositorySettings settings) {
    return new SkillRepository(Store.local(folder), settings);
  }

  /** A repository in a SPARQL 1.1 store; nothing is sent before the first operation. */
  public static SkillRepository connect(RemoteEndpoint endpoint) {
    return connect(endpoint, RepositorySettings.DEFAULT);
  }

  public static SkillRepository connect(RemoteEndpoint endpoint, RepositorySettings settings) {
    return new SkillRepository(Store.remote(endpoint), settings);
  }

  /** Where it is: the folder or the dataset URL (never credentials). */
  public String location() {
    return store.location();
  }

  /** The embedded TDB2 folder's size in bytes; -1 for a remote store. */
  public long sizeOnDisk() {
    if (!store.isLocal()) {
      return -1;
    }
    try (var files = Files.walk(Path.of(store.location()))) {
      return files.filter(Files::isRegularFile).mapToLong(f -> f.toFile().length()).sum();
    } catch (IOException e) {
      return -1;
    }
  }

  /**
   * Adds domains ({@code .pddls}, {@code .pddl}, {@code .json}, {@code .jsonld}) and knowledge (the RDF and
   * OWL syntaxes of {@code --kb}). Every file is checked first; one bad file, or knowledge that makes the
   * repository's inconsistent, and an {@link org.pddls.core.diag.InputException} carries the diagnostics,
   * with nothing written.
   *
   * @param publisher the publisher's IRI, or null: then the namespace of the IRI the domain's context binds its
   *     name to, else {@code urn:pddls:repository:publisher:unknown}
   */
  public AddResult add(List<Path> files, String publisher, ErrorHandler handler) {
    Objects.requireNonNull(files, "files");
    try {
      return new AddOperation(store, contexts, knowledgeSettings, reasonerSettings).add(files, publisher, handler);
    } finally {
      snapshot = null;
    }
  }

  /**
   * Removes a domain (by name, by the IRI its context gives it, or by its graph's IRI) or a knowledge graph (by
   * file name or graph IRI), in one transaction; what was removed, empty when nothing matched.
   *
   * @throws RepositoryException when a name matches domains of several publishers
   */
  public List<String> remove(String nameOrIri) {
    CatalogReads catalog = CatalogReads.of(store);
    ContentWrites writes = new ContentWrites();
    List<String> removed = new ArrayList<>();
    List<DomainEntry> domains = catalog.domains().stream().filter(d -> d.graph().equals(nameOrIri)
        || nameOrIri.equals(d.iri()) || d.name().equalsIgnoreCase(nameOrIri)).toList();
    if (domains.size() > 1 && domains.stream().map(DomainEntry::publisher).distinct().count() > 1
        && domains.stream().noneMatch(d -> d.graph().equals(nameOrIri))) {
      throw new RepositoryException(nameOrIri, "repo-ambiguous", "names domains of "
          + domains.stream().map(DomainEntry::publisher).distinct().toList(), "remove it by its graph IRI (repo list)");
    }
    for (DomainEntry d : domains) {
      writes.dropDomain(RepoVocabulary.uri(d.graph()));
      removed.add(d.name() + " (" + d.publisher() + ", version " + d.version() + ")");
    }
    for (KnowledgeEntry k : catalog.knowledge()) {
      if (k.graph().equals(nameOrIri) || k.fileName().equals(nameOrIri)) {
        writes.dropKnowledge(RepoVocabulary.uri(k.graph()));
        removed.add(k.fileName() + " (knowledge)");
      }
    }
    if (!writes.isEmpty()) {
      store.apply(writes);
      snapshot = null;
    }
    return removed;
  }

  public List<SkillEntry> skills(SkillFilter filter) {
    return CatalogReads.of(store).skills().stream().filter(filter::matches).toList();
  }

  public List<DomainEntry> domains() {
    return CatalogQueries.domains(store, true);
  }

  /** The domain versions without their skill counts, as the current snapshot has them. */
  List<DomainEntry> domainVersions() {
    return snapshot().domains();
  }

  /**
   * What plan queries read of the repository's current state: kept while the store's change stamp stays the
   * same, so that a warm plan query asks the store one question (the stamp) besides what it has not asked yet.
   */
  CatalogSnapshot snapshot() {
    CatalogSnapshot s = CatalogSnapshot.current(store, snapshot);
    snapshot = s;
    return s;
  }

  public List<KnowledgeEntry> knowledge() {
    return CatalogQueries.knowledge(store);
  }

  /** A domain's text exactly as added, by its graph IRI. */
  public String domainText(DomainEntry domain) {
    Query q = Store.bind(DOMAIN_TEXT, Map.of("g", RepoVocabulary.uri(domain.graph())));
    List<Binding> rows = store.select(q);
    if (rows.isEmpty()) {
      throw new RepositoryException(store.location(), "repo-missing-text",
          "the graph of domain " + domain.name() + " has no text", "add the domain again");
    }
    return rows.get(0).get("text").getLiteralLexicalForm();
  }

  /** A domain read back from its stored text (parsed once per process: a domain version never changes). */
  public Domain domain(DomainEntry entry, ErrorHandler handler) {
    Domain cached = parsedDomains.get(entry.graph());
    if (cached != null) {
      return cached;
    }
    Domain d = (Domain) Documents.read(domainText(entry), entry.fileName(), handler);
    parsedDomains.put(entry.graph(), d);
    return d;
  }

  /**
   * A skill (by IRI) or a domain (by name, IRI or graph IRI) as PDDLS: a domain's text as added; a skill as its
   * domain written with that action alone.
   */
  public Optional<String> show(String iri, ErrorHandler handler) {
    CatalogReads catalog = CatalogReads.of(store);
    for (DomainEntry d : catalog.domains()) {
      if (d.graph().equals(iri) || iri.equals(d.iri()) || d.name().equalsIgnoreCase(iri)) {
        return Optional.of(domainText(d));
      }
    }
    for (SkillEntry s : catalog.skills()) {
      if (s.iri().equals(iri)) {
        DomainEntry d = catalog.domains().stream()
            .filter(x -> x.name().equals(s.domain()) && x.publisher().equals(s.publisher())).findFirst().orElseThrow();
        Domain domain = domain(d, handler);
        Domain.Builder b = domain.toBuilder().structures(domain.structures().stream()
            .filter(x -> !(x instanceof Action) || x.name().equals(s.name())).toList());
        return Optional.of(PddlWriter.create(WriterSettings.PDDLS).write(b.build()));
      }
    }
    return Optional.empty();
  }

  /**
   * One read-only SPARQL query; an update (or {@code SERVICE}) is refused before anything is executed.
   *
   * @param source how errors name the query (its file, or {@code query})
   */
  public QueryResult query(String sparql, long timeoutMillis, int cap, String source) {
    return QueryOperation.run(store, sparql, timeoutMillis, cap, source);
  }

  /**
   * The embedded store's dataset, to publish it read-only (the service's {@code /repo/sparql} and {@code
   * /repo/data}); empty for a remote store, which publishes itself. Never write through it: every change goes
   * through {@link #add} and {@link #remove}, which keep the catalog.
   */
  public Optional<DatasetGraph> localDataset() {
    return store.isLocal() ? Optional.of(store.localDataset()) : Optional.empty();
  }

  /** The named graph of a knowledge file. */
  public Graph knowledgeGraph(KnowledgeEntry entry) {
    return store.graph(RepoVocabulary.uri(entry.graph()));
  }

  /** Every knowledge graph, merged (a copy). */
  public Graph knowledgeUnion() {
    Graph union = GraphFactory.createDefaultGraph();
    snapshot().knowledgeUnion().find().forEachRemaining(union::add);
    return union;
  }

  /**
   * Every domain back into {@code folder} under the name it was added with, byte-identical (one folder per
   * publisher when two publishers' files share a name), and each knowledge graph as Turtle.
   *
   * @return the files written
   */
  public List<Path> export(Path folder) throws IOException {
    Files.createDirectories(folder);
    List<Path> written = new ArrayList<>();
    CatalogReads catalog = CatalogReads.of(store);
    List<DomainEntry> domains = catalog.domains();
    for (DomainEntry d : domains) {
      boolean shared = domains.stream().filter(x -> x.fileName().equals(d.fileName())).count() > 1;
      Path target = shared ? folder.resolve(Iris.segment(d.publisher())).resolve(d.fileName())
          : folder.resolve(d.fileName());
      write(target, domainText(d).getBytes(StandardCharsets.UTF_8));
      written.add(target);
    }
    for (KnowledgeEntry k : catalog.knowledge()) {
      String base = k.fileName().replaceFirst("\\.[^.]*$", "");
      Path target = folder.resolve(base + ".ttl");
      if (written.contains(target)) {
        target = folder.resolve(base + "-" + k.sha256().substring(0, 8) + ".ttl");
      }
      write(target, Graphs.toTurtle(knowledgeGraph(k)).getBytes(StandardCharsets.UTF_8));
      written.add(target);
    }
    return written;
  }

  private static void write(Path target, byte[] bytes) throws IOException {
    Files.createDirectories(target.toAbsolutePath().getParent());
    Path tmp = Files.createTempFile(target.toAbsolutePath().getParent(), ".export-", ".tmp");
    try (OutputStream out = Files.newOutputStream(tmp)) {
      out.write(bytes);
    }
    Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
  }

  Store store() {
    return store;
  }

  ContextResolver contexts() {
    return contexts;
  }

  KnowledgeSettings knowledgeSettings() {
    return knowledgeSettings;
  }

  /** The domain the name gives, for a problem's {@code :domain}. */
  DomainEntry primaryDomain(CatalogSnapshot catalog, String name, String source) {
    List<DomainEntry> matches = catalog.domains().stream()
        .filter(d -> d.name().toLowerCase(Locale.ROOT).equals(name.toLowerCase(Locale.ROOT))).toList();
    if (matches.isEmpty()) {
      throw new RepositoryException(source, "repo-unknown-domain",
          "the repository " + location() + " has no domain " + name, "add it with pddls repo add, or see pddls repo list");
    }
    if (matches.size() > 1) {
      throw new RepositoryException(source, "repo-ambiguous", "domain " + name + " is published by "
          + matches.stream().map(DomainEntry::publisher).toList(), "rename one of them");
    }
    return matches.get(0);
  }

  Node graphNode(DomainEntry d) {
    return RepoVocabulary.uri(d.graph());
  }

  @Override
  public void close() {
    store.close();
  }
}
