package org.pddls.repository.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.query.Query;
import org.apache.jena.query.QueryFactory;
import org.apache.jena.sparql.core.Var;
import org.apache.jena.sparql.engine.binding.Binding;
import org.apache.jena.sparql.engine.binding.BindingFactory;
import org.apache.jena.sparql.graph.GraphFactory;
import org.apache.jena.vocabulary.RDFS;
import org.pddls.repository.DomainEntry;
import org.pddls.repository.SelectedSkill;
import org.pddls.repository.SkillSelection;

/**
 * Relevance lifted to IRIs, before grounding: from the goal's predicate IRIs, closed by the knowledge
 * ({@link KnowledgeClosure}); a skill that adds a needed predicate is relevant, and its preconditions are
 * needed in turn; to a fixpoint. A relevant skill with a parameter type no object of the problem or the
 * knowledge (nor a constant of its domain) can fill is dropped. Each round is one query to the store with the
 * new predicates as a {@code VALUES} block: the catalog is never read whole.
 */
public final class Selector {

  private static final String PREFIXES = "PREFIX pddls: <uri:pddls#>\nPREFIX dcterms: <http://purl.org/dc/terms/>\n";

  private static final Query ADDERS = QueryFactory.create(PREFIXES
      + "SELECT ?e ?iri ?name ?g ?p WHERE { GRAPH <" + RepoVocabulary.CATALOG.getURI() + "> {"
      + " ?e pddls:addsPredicate ?p ; pddls:skillIri ?iri ; pddls:skillName ?name ; pddls:inDomain ?g } }");

  private static final Query DETAILS = QueryFactory.create(PREFIXES
      + "SELECT ?e ?kind ?x WHERE { GRAPH <" + RepoVocabulary.CATALOG.getURI() + "> {"
      + " { ?e pddls:requiresPredicate ?x BIND(\"requires\" AS ?kind) }"
      + " UNION { ?e pddls:parameter ?b . ?b pddls:parameterType ?x BIND(\"type\" AS ?kind) } } }");

  private static final Query SKILLS_OF = QueryFactory.create(PREFIXES
      + "SELECT ?e ?iri ?name WHERE { GRAPH <" + RepoVocabulary.CATALOG.getURI() + "> {"
      + " ?e a pddls:Skill ; pddls:inDomain ?g ; pddls:skillIri ?iri ; pddls:skillName ?name } }"
      + " ORDER BY ?name");

  private static final Query DOMAIN_FACTS = QueryFactory.create(PREFIXES
      + "SELECT ?g ?t ?sup WHERE { GRAPH <" + RepoVocabulary.CATALOG.getURI() + "> {"
      + " { ?s pddls:inDomain ?g ; pddls:typeIri ?t ; pddls:subtypeOf ?sup }"
      + " UNION { ?g pddls:constantType ?t } } }");

  private static final Query SKILL_COUNT = QueryFactory.create(PREFIXES
      + "SELECT (COUNT(?e) AS ?n) WHERE { GRAPH <" + RepoVocabulary.CATALOG.getURI() + "> { ?e a pddls:Skill } }");

  private final Store store;
  private final KnowledgeClosure knowledge;
  private final Map<String, DomainEntry> domainsByGraph;

  public Selector(Store store, Graph knowledgeGraph, List<DomainEntry> domains) {
    this.store = store;
    this.knowledge = new KnowledgeClosure(knowledgeGraph);
    this.domainsByGraph = new HashMap<>();
    domains.forEach(d -> domainsByGraph.put(d.graph(), d));
  }

  private record Candidate(String entry, String iri, String name, String graph, String addedNeed) {}

  /**
   * @param primary the primary domain (taken whole)
   * @param goalPredicates the goal's predicate IRIs
   * @param objectTypes the type IRIs of the problem's objects
   */
  public SkillSelection relevant(DomainEntry primary, Set<String> goalPredicates, Set<String> objectTypes) {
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
    Set<String> available = new HashSet<>(objectTypes);
    available.addAll(knowledge.assertedClasses());
    available.addAll(constantTypes.getOrDefault(primary.graph(), Set.of()));
    Set<String> fillable = knowledge.supertypes(available, subtypes);

    Set<String> needed = knowledge.needed(goalPredicates);
    Set<String> frontier = new LinkedHashSet<>(needed);
    Map<String, Candidate> selected = new LinkedHashMap<>();
    Set<String> rejected = new HashSet<>();
    List<String> dropped = new ArrayList<>();
    while (!frontier.isEmpty()) {
      List<Candidate> fresh = new ArrayList<>();
      for (Binding b : store.select(withValues(ADDERS, "p", frontier))) {
        String e = b.get("e").getURI();
        if (!selected.containsKey(e) && !rejected.contains(e) && fresh.stream().noneMatch(c -> c.entry().equals(e))) {
          fresh.add(new Candidate(e, b.get("iri").getURI(), b.get("name").getLiteralLexicalForm(),
              b.get("g").getURI(), b.get("p").getURI()));
        }
      }
      frontier = new LinkedHashSet<>();
      if (fresh.isEmpty()) {
        break;
      }
      Map<String, Set<String>> requires = new HashMap<>();
      Map<String, Set<String>> types = new HashMap<>();
      for (Binding b : store.select(withValues(DETAILS, "e", fresh.stream().map(Candidate::entry).toList()))) {
        String e = b.get("e").getURI();
        Map<String, Set<String>> into = b.get("kind").getLiteralLexicalForm().equals("requires") ? requires : types;
        into.computeIfAbsent(e, k -> new HashSet<>()).add(b.get("x").getURI());
      }
      for (Candidate c : fresh) {
        Set<String> own = knowledge.supertypes(constantTypes.getOrDefault(c.graph(), Set.of()), subtypes);
        boolean fills = types.getOrDefault(c.entry(), Set.of()).stream()
            .allMatch(t -> fillable.contains(t) || own.contains(t));
        if (!fills) {
          rejected.add(c.entry());
          dropped.add(c.iri());
          continue;
        }
        selected.put(c.entry(), c);
        Set<String> more = knowledge.needed(requires.getOrDefault(c.entry(), Set.of()));
        for (String p : more) {
          if (needed.add(p)) {
            frontier.add(p);
          }
        }
      }
    }
    List<SelectedSkill> out = new ArrayList<>(primarySkills(primary, "primary-domain"));
    Set<String> taken = new HashSet<>();
    out.forEach(s -> taken.add(s.iri() + " " + s.domain()));
    for (Candidate c : selected.values()) {
      DomainEntry d = domainsByGraph.get(c.graph());
      if (d != null && taken.add(c.iri() + " " + d.name())) {
        out.add(new SelectedSkill(c.iri(), c.name(), d.name(), d.publisher(), d.version(), c.addedNeed(), "relevant"));
      }
    }
    return new SkillSelection(primary, "relevant", out, skillCount(), needed, dropped);
  }

  /** Every skill of the repository ({@code --skills all}). */
  public SkillSelection all(DomainEntry primary) {
    List<SelectedSkill> out = new ArrayList<>(primarySkills(primary, "primary-domain"));
    for (DomainEntry d : domainsByGraph.values().stream()
        .sorted(java.util.Comparator.comparing(DomainEntry::name)).toList()) {
      if (!d.graph().equals(primary.graph())) {
        out.addAll(primarySkills(d, "all"));
      }
    }
    return new SkillSelection(primary, "all", out, skillCount(), Set.of(), List.of());
  }

  /** The primary domain's skills and those picked by IRI ({@code --skills IRI,IRI}); unknown IRIs are errors. */
  public SkillSelection picked(DomainEntry primary, List<String> iris, List<String> unknown) {
    List<SelectedSkill> out = new ArrayList<>(primarySkills(primary, "primary-domain"));
    Set<String> found = new HashSet<>();
    for (DomainEntry d : domainsByGraph.values()) {
      if (d.graph().equals(primary.graph())) {
        continue;
      }
      for (SelectedSkill s : primarySkills(d, "picked")) {
        if (iris.contains(s.iri())) {
          out.add(s);
          found.add(s.iri());
        }
      }
    }
    for (SelectedSkill s : out) {
      found.add(s.iri());
    }
    iris.stream().filter(i -> !found.contains(i)).forEach(unknown::add);
    return new SkillSelection(primary, "picked", out, skillCount(), Set.of(), List.of());
  }

  private List<SelectedSkill> primarySkills(DomainEntry d, String reason) {
    List<SelectedSkill> out = new ArrayList<>();
    Query q = Store.bind(SKILLS_OF, Map.of("g", RepoVocabulary.uri(d.graph())));
    for (Binding b : store.select(q)) {
      out.add(new SelectedSkill(b.get("iri").getURI(), b.get("name").getLiteralLexicalForm(), d.name(),
          d.publisher(), d.version(), null, reason));
    }
    return out;
  }

  private int skillCount() {
    List<Binding> rows = store.select(SKILL_COUNT);
    return rows.isEmpty() ? 0 : Integer.parseInt(rows.get(0).get("n").getLiteralLexicalForm());
  }

  /** The query with a {@code VALUES ?var { ... }} block of IRIs: data as nodes, not text. */
  static Query withValues(Query template, String var, java.util.Collection<String> iris) {
    Query q = template.cloneQuery();
    Var v = Var.alloc(var);
    List<Binding> rows = new ArrayList<>(iris.size());
    iris.forEach(i -> rows.add(BindingFactory.binding(v, RepoVocabulary.uri(i))));
    q.setValuesDataBlock(List.of(v), rows);
    return q;
  }
}
