package org.pddls.repository.internal;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.pddls.repository.DomainEntry;
import org.pddls.repository.KnowledgeEntry;
import org.pddls.repository.SkillEntry;

/**
 * The catalog graph read whole (Graph Store Protocol GET of one graph) and turned into entries: what
 * {@code list}, {@code show}, {@code remove} and {@code export} need. Selection does not read it whole: it asks
 * the store by predicate ({@link Selector}).
 */
public final class CatalogReads {

  private final Graph catalog;

  public CatalogReads(Graph catalog) {
    this.catalog = catalog;
  }

  public static CatalogReads of(Store store) {
    return new CatalogReads(store.graph(RepoVocabulary.CATALOG));
  }

  public List<DomainEntry> domains() {
    List<DomainEntry> out = new ArrayList<>();
    Map<Node, Integer> skillCounts = new HashMap<>();
    catalog.find(Node.ANY, RepoVocabulary.IN_DOMAIN, Node.ANY).forEachRemaining(t -> {
      if (catalog.contains(t.getSubject(), ContentWrites.type(), RepoVocabulary.SKILL)) {
        skillCounts.merge(t.getObject(), 1, Integer::sum);
      }
    });
    catalog.find(Node.ANY, ContentWrites.type(), RepoVocabulary.DOMAIN_VERSION).forEachRemaining(t -> {
      Node g = t.getSubject();
      out.add(new DomainEntry(g.getURI(), string(g, RepoVocabulary.DOMAIN_NAME), iri(g, RepoVocabulary.DOMAIN_IRI),
          iri(g, RepoVocabulary.PUBLISHER), (int) number(g, RepoVocabulary.VERSION),
          string(g, RepoVocabulary.FILE_NAME), string(g, RepoVocabulary.SHA256), skillCounts.getOrDefault(g, 0)));
    });
    out.sort(Comparator.comparing(DomainEntry::name).thenComparing(DomainEntry::publisher));
    return out;
  }

  public List<KnowledgeEntry> knowledge() {
    List<KnowledgeEntry> out = new ArrayList<>();
    catalog.find(Node.ANY, ContentWrites.type(), RepoVocabulary.KNOWLEDGE_GRAPH).forEachRemaining(t -> {
      Node g = t.getSubject();
      out.add(new KnowledgeEntry(g.getURI(), string(g, RepoVocabulary.FILE_NAME), iri(g, RepoVocabulary.PUBLISHER),
          string(g, RepoVocabulary.SHA256), number(g, RepoVocabulary.TRIPLE_COUNT)));
    });
    out.sort(Comparator.comparing(KnowledgeEntry::fileName).thenComparing(KnowledgeEntry::publisher));
    return out;
  }

  public List<SkillEntry> skills() {
    Map<String, DomainEntry> domains = new HashMap<>();
    Map<String, List<String>> requirements = new HashMap<>();
    for (DomainEntry d : domains()) {
      domains.put(d.graph(), d);
      requirements.put(d.graph(), strings(RepoVocabulary.uri(d.graph()), RepoVocabulary.REQUIREMENT));
    }
    List<SkillEntry> out = new ArrayList<>();
    catalog.find(Node.ANY, ContentWrites.type(), RepoVocabulary.SKILL).forEachRemaining(t -> {
      Node e = t.getSubject();
      DomainEntry d = domains.get(iri(e, RepoVocabulary.IN_DOMAIN));
      if (d == null) {
        return;
      }
      TreeMap<Long, String> params = new TreeMap<>();
      catalog.find(e, RepoVocabulary.HAS_PARAMETER, Node.ANY).forEachRemaining(p -> {
        Node b = p.getObject();
        Node type = first(b, RepoVocabulary.PARAMETER_TYPE);
        params.put(number(b, RepoVocabulary.POSITION), type == null ? "" : type.getURI());
      });
      out.add(new SkillEntry(iri(e, RepoVocabulary.SKILL_IRI), string(e, RepoVocabulary.SKILL_NAME), d.name(),
          d.publisher(), d.version(), new ArrayList<>(params.values()), iris(e, RepoVocabulary.REQUIRES),
          iris(e, RepoVocabulary.ADDS), iris(e, RepoVocabulary.DELETES), requirements.get(d.graph())));
    });
    out.sort(Comparator.comparing(SkillEntry::domain).thenComparing(SkillEntry::publisher)
        .thenComparing(SkillEntry::name));
    return out;
  }

  private Node first(Node s, Node p) {
    var it = catalog.find(s, p, Node.ANY);
    try {
      return it.hasNext() ? it.next().getObject() : null;
    } finally {
      it.close();
    }
  }

  private String string(Node s, Node p) {
    Node o = first(s, p);
    return o == null ? null : o.getLiteralLexicalForm();
  }

  private String iri(Node s, Node p) {
    Node o = first(s, p);
    return o == null || !o.isURI() ? null : o.getURI();
  }

  private long number(Node s, Node p) {
    Node o = first(s, p);
    return o == null ? 0 : Long.parseLong(o.getLiteralLexicalForm());
  }

  private List<String> iris(Node s, Node p) {
    Set<String> out = new LinkedHashSet<>();
    catalog.find(s, p, Node.ANY).forEachRemaining((Triple t) -> out.add(t.getObject().getURI()));
    return out.stream().sorted().toList();
  }

  private List<String> strings(Node s, Node p) {
    List<String> out = new ArrayList<>();
    catalog.find(s, p, Node.ANY).forEachRemaining(t -> out.add(t.getObject().getLiteralLexicalForm()));
    return out.stream().sorted().toList();
  }
}
