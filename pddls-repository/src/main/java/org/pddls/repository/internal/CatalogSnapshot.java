package org.pddls.repository.internal;

import java.util.ArrayList;
import java.util.Collection;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.function.Supplier;
import org.apache.jena.graph.Graph;
import org.apache.jena.query.Query;
import org.apache.jena.query.QueryFactory;
import org.apache.jena.sparql.core.Var;
import org.apache.jena.sparql.engine.binding.Binding;
import org.apache.jena.sparql.engine.binding.BindingFactory;
import org.apache.jena.sparql.graph.GraphFactory;
import org.apache.jena.sparql.syntax.ElementData;
import org.apache.jena.sparql.syntax.ElementGroup;
import org.apache.jena.vocabulary.RDFS;
import org.pddls.repository.DomainEntry;
import org.pddls.repository.KnowledgeEntry;

/**
 * What plan queries read of one state of the repository, read from the store once and then kept: the domain
 * versions, the knowledge graphs, the domains' declared subtypes and constant types, and, as selection asks
 * for them, the skills adding each predicate and each skill's requirements and parameter types. A snapshot
 * belongs to one change stamp ({@link ContentWrites}); when the stamp in the store differs, the repository
 * takes a new snapshot, so a change by this process or any other is seen by the next plan query.
 *
 * <p>Safe for concurrent plan queries: the parts are computed at most a few times over and never change.
 */
public final class CatalogSnapshot {

  private static final String PREFIXES = RepoVocabulary.SPARQL_PREFIXES;
  private static final String CATALOG = RepoVocabulary.CATALOG_TERM;

  private static final Query STAMP = QueryFactory.create(PREFIXES
      + "SELECT ?stamp WHERE { GRAPH " + CATALOG + " { " + CATALOG + " pddls:changeStamp ?stamp } }");

  /** A skill {@code ?e}'s requirements and parameter types, one row each: {@code ?kind} says which {@code ?x} is. */
  private static final String DETAIL_ROWS = "{ ?e pddls:requiresPredicate ?x BIND(\"requires\" AS ?kind) }"
      + " UNION { ?e pddls:parameter ?b . ?b pddls:parameterType ?x BIND(\"type\" AS ?kind) }";

  /** The skills adding the predicates, each with its requirements and parameter types: one query a round. */
  private static final Query ADDERS = QueryFactory.create(PREFIXES
      + "SELECT ?e ?iri ?name ?g ?p ?kind ?x WHERE { GRAPH " + CATALOG + " {"
      + " ?e pddls:addsPredicate ?p ; pddls:skillIri ?iri ; pddls:skillName ?name ; pddls:inDomain ?g"
      + " OPTIONAL { " + DETAIL_ROWS + " } } }");

  private static final Query DETAILS = QueryFactory.create(PREFIXES
      + "SELECT ?e ?kind ?x WHERE { GRAPH " + CATALOG + " { " + DETAIL_ROWS + " } }");

  private static final Query SKILLS_OF = QueryFactory.create(PREFIXES
      + "SELECT ?e ?iri ?name WHERE { GRAPH " + CATALOG + " {"
      + " ?e a pddls:Skill ; pddls:inDomain ?g ; pddls:skillIri ?iri ; pddls:skillName ?name } }"
      + " ORDER BY ?name");

  private static final Query DOMAIN_FACTS = QueryFactory.create(PREFIXES
      + "SELECT ?g ?t ?sup WHERE { GRAPH " + CATALOG + " {"
      + " { ?s pddls:inDomain ?g ; pddls:typeIri ?t ; pddls:subtypeOf ?sup }"
      + " UNION { ?g pddls:constantType ?t } } }");

  private static final Query SKILL_COUNT = QueryFactory.create(PREFIXES
      + "SELECT (COUNT(?e) AS ?n) WHERE { GRAPH " + CATALOG + " { ?e a pddls:Skill } }");

  /** A skill that adds a predicate. */
  public record Adder(String entry, String iri, String name, String graph, String predicate) {}

  /** A skill's required predicates and parameter types. */
  public record Details(Set<String> requires, Set<String> types) {}

  /** A skill of a domain version. */
  public record Skill(String iri, String name) {}

  /** The domains' declared subtypes (as {@code rdfs:subClassOf}) and each domain's constants' types. */
  public record DomainFacts(Graph subtypes, Map<String, Set<String>> constantTypes) {}

  /** A knowledge graph with its N-Triples text, as the knowledge base reads it. */
  public record Knowledge(KnowledgeEntry entry, Graph graph, String nTriples) {}

  private final Store store;
  private final String stamp;
  private final Lazy<List<DomainEntry>> domains;
  private final Lazy<List<Knowledge>> knowledge;
  private final Lazy<Graph> knowledgeUnion;
  private final Lazy<DomainFacts> facts;
  private final Lazy<Integer> skillCount;
  private final Map<String, List<Adder>> adders = new ConcurrentHashMap<>();
  private final Map<String, Details> details = new ConcurrentHashMap<>();
  private final Map<String, List<Skill>> skillsOf = new ConcurrentHashMap<>();

  private CatalogSnapshot(Store store, String stamp) {
    this.store = store;
    this.stamp = stamp;
    this.domains = new Lazy<>(() -> List.copyOf(CatalogQueries.domains(store, false)));
    this.knowledge = new Lazy<>(this::readKnowledge);
    this.knowledgeUnion = new Lazy<>(this::union);
    this.facts = new Lazy<>(this::readFacts);
    this.skillCount = new Lazy<>(this::countSkills);
  }

  /** The change stamp the store holds now ("" for a repository no change of this version wrote). */
  public static String stamp(Store store) {
    List<Binding> rows = store.select(STAMP);
    return rows.isEmpty() ? "" : rows.get(0).get("stamp").getLiteralLexicalForm();
  }

  /** {@code previous} if the store's stamp is still its own, else a fresh snapshot (nothing read yet). */
  public static CatalogSnapshot current(Store store, CatalogSnapshot previous) {
    String now = stamp(store);
    return previous != null && previous.stamp.equals(now) ? previous : new CatalogSnapshot(store, now);
  }

  public List<DomainEntry> domains() {
    return domains.get();
  }

  public List<Knowledge> knowledge() {
    return knowledge.get();
  }

  /** Every knowledge graph merged: read-only. */
  public Graph knowledgeUnion() {
    return knowledgeUnion.get();
  }

  public DomainFacts facts() {
    return facts.get();
  }

  public int skillCount() {
    return skillCount.get();
  }

  /**
   * The skills adding each of the predicates; the ones not asked before in one store query, which also
   * brings those skills' {@link #details}.
   */
  public Map<String, List<Adder>> adders(Collection<String> predicates) {
    List<String> missing = predicates.stream().filter(p -> !adders.containsKey(p)).distinct().toList();
    if (!missing.isEmpty()) {
      Map<String, Map<String, Adder>> found = new HashMap<>();
      missing.forEach(p -> found.put(p, new LinkedHashMap<>()));
      Map<String, Set<String>> requires = new HashMap<>();
      Map<String, Set<String>> types = new HashMap<>();
      for (Binding b : store.select(withValues(ADDERS, "p", missing))) {
        String p = b.get("p").getURI();
        String e = b.get("e").getURI();
        found.get(p).computeIfAbsent(e, k -> new Adder(e, b.get("iri").getURI(),
            b.get("name").getLiteralLexicalForm(), b.get("g").getURI(), p));
        requires.computeIfAbsent(e, k -> new HashSet<>());
        types.computeIfAbsent(e, k -> new HashSet<>());
        if (b.get("kind") != null) {
          Map<String, Set<String>> into = b.get("kind").getLiteralLexicalForm().equals("requires") ? requires : types;
          into.get(e).add(b.get("x").getURI());
        }
      }
      requires.forEach((e, r) -> details.putIfAbsent(e, new Details(Set.copyOf(r), Set.copyOf(types.get(e)))));
      found.forEach((p, byEntry) -> adders.putIfAbsent(p, List.copyOf(byEntry.values())));
    }
    Map<String, List<Adder>> out = new LinkedHashMap<>();
    predicates.forEach(p -> out.put(p, adders.get(p)));
    return out;
  }

  /** Each skill entry's requirements and parameter types; the ones not asked before in one store query. */
  public Map<String, Details> details(Collection<String> entries) {
    List<String> missing = entries.stream().filter(e -> !details.containsKey(e)).distinct().toList();
    if (!missing.isEmpty()) {
      Map<String, Set<String>> requires = new HashMap<>();
      Map<String, Set<String>> types = new HashMap<>();
      for (Binding b : store.select(withValues(DETAILS, "e", missing))) {
        String e = b.get("e").getURI();
        Map<String, Set<String>> into = b.get("kind").getLiteralLexicalForm().equals("requires") ? requires : types;
        into.computeIfAbsent(e, k -> new HashSet<>()).add(b.get("x").getURI());
      }
      for (String e : missing) {
        details.putIfAbsent(e, new Details(Set.copyOf(requires.getOrDefault(e, Set.of())),
            Set.copyOf(types.getOrDefault(e, Set.of()))));
      }
    }
    Map<String, Details> out = new LinkedHashMap<>();
    entries.forEach(e -> out.put(e, details.get(e)));
    return out;
  }

  /** The skills of one domain version, by name. */
  public List<Skill> skillsOf(String graph) {
    return skillsOf.computeIfAbsent(graph, g -> {
      List<Skill> out = new ArrayList<>();
      for (Binding b : store.select(Store.bind(SKILLS_OF, Map.of("g", RepoVocabulary.uri(g))))) {
        out.add(new Skill(b.get("iri").getURI(), b.get("name").getLiteralLexicalForm()));
      }
      return List.copyOf(out);
    });
  }

  private List<Knowledge> readKnowledge() {
    List<Knowledge> out = new ArrayList<>();
    for (KnowledgeEntry k : CatalogQueries.knowledge(store)) {
      Graph g = store.graph(RepoVocabulary.uri(k.graph()));
      out.add(new Knowledge(k, g, Graphs.toNTriples(g)));
    }
    return List.copyOf(out);
  }

  private Graph union() {
    Graph union = GraphFactory.createDefaultGraph();
    for (Knowledge k : knowledge()) {
      k.graph().find().forEachRemaining(union::add);
    }
    return union;
  }

  private DomainFacts readFacts() {
    Graph subtypes = GraphFactory.createDefaultGraph();
    Map<String, Set<String>> constantTypes = new HashMap<>();
    for (Binding b : store.select(DOMAIN_FACTS)) {
      String g = b.get("g").getURI();
      if (b.get("sup") != null) {
        subtypes.add(b.get("t"), RDFS.subClassOf.asNode(), b.get("sup"));
      } else {
        constantTypes.computeIfAbsent(g, k -> new HashSet<>()).add(b.get("t").getURI());
      }
    }
    return new DomainFacts(subtypes, constantTypes);
  }

  private int countSkills() {
    List<Binding> rows = store.select(SKILL_COUNT);
    return rows.isEmpty() ? 0 : Integer.parseInt(rows.get(0).get("n").getLiteralLexicalForm());
  }

  /**
   * The query with a {@code VALUES ?var { ... }} block of IRIs first in its pattern: data as nodes, not text.
   * First, not after the pattern as a query's trailing {@code VALUES}: so the store looks the values up in
   * its indexes instead of matching the pattern over the whole catalog and joining afterwards.
   */
  static Query withValues(Query template, String var, Collection<String> iris) {
    Query q = template.cloneQuery();
    Var v = Var.alloc(var);
    ElementData data = new ElementData();
    data.add(v);
    iris.forEach(i -> data.add(BindingFactory.binding(v, RepoVocabulary.uri(i))));
    ElementGroup pattern = new ElementGroup();
    pattern.addElement(data);
    if (q.getQueryPattern() instanceof ElementGroup g) {
      g.getElements().forEach(pattern::addElement);
    } else {
      pattern.addElement(q.getQueryPattern());
    }
    q.setQueryPattern(pattern);
    return q;
  }

  /** A value computed on first use. */
  private static final class Lazy<T> {
    private final Supplier<T> make;
    private volatile T value;

    Lazy(Supplier<T> make) {
      this.make = make;
    }

    T get() {
      T v = value;
      if (v == null) {
        v = make.get();
        value = v;
      }
      return v;
    }
  }
}
