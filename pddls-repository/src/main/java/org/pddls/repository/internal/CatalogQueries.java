package org.pddls.repository.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.apache.jena.graph.Node;
import org.apache.jena.query.Query;
import org.apache.jena.query.QueryFactory;
import org.apache.jena.sparql.engine.binding.Binding;
import org.pddls.repository.DomainEntry;
import org.pddls.repository.KnowledgeEntry;

/**
 * The catalog's domain versions and knowledge graphs by SPARQL SELECT: rows per domain or file, never the
 * whole catalog, so a plan query over 10,000 skills reads what it needs only.
 */
public final class CatalogQueries {

  private static final String PREFIXES = RepoVocabulary.SPARQL_PREFIXES;
  private static final String CATALOG = RepoVocabulary.CATALOG_TERM;

  private static final Query DOMAINS = QueryFactory.create(PREFIXES
      + "SELECT ?g ?name ?iri ?pub ?ver ?file ?sha WHERE { GRAPH " + CATALOG + " {"
      + " ?g a pddls:DomainVersion ; pddls:domainName ?name ; dcterms:publisher ?pub ; pddls:version ?ver ;"
      + " pddls:fileName ?file ; pddls:sha256 ?sha OPTIONAL { ?g pddls:domainIri ?iri } } }"
      + " ORDER BY ?name ?pub");

  private static final Query SKILL_COUNTS = QueryFactory.create(PREFIXES
      + "SELECT ?g (COUNT(?e) AS ?n) WHERE { GRAPH " + CATALOG + " { ?e a pddls:Skill ; pddls:inDomain ?g } }"
      + " GROUP BY ?g");

  private static final Query KNOWLEDGE = QueryFactory.create(PREFIXES
      + "SELECT ?g ?file ?pub ?sha ?n WHERE { GRAPH " + CATALOG + " {"
      + " ?g a pddls:KnowledgeGraph ; pddls:fileName ?file ; dcterms:publisher ?pub ; pddls:sha256 ?sha ;"
      + " pddls:tripleCount ?n } } ORDER BY ?file ?pub");

  private CatalogQueries() {}

  /** The domain versions; {@code withSkillCounts} false gives 0 skills each (one query fewer). */
  public static List<DomainEntry> domains(Store store, boolean withSkillCounts) {
    Map<String, Integer> counts = new HashMap<>();
    if (withSkillCounts) {
      for (Binding b : store.select(SKILL_COUNTS)) {
        counts.put(b.get("g").getURI(), Integer.parseInt(b.get("n").getLiteralLexicalForm()));
      }
    }
    List<DomainEntry> out = new ArrayList<>();
    for (Binding b : store.select(DOMAINS)) {
      String g = b.get("g").getURI();
      Node iri = b.get("iri");
      out.add(new DomainEntry(g, text(b, "name"), iri == null ? null : iri.getURI(), b.get("pub").getURI(),
          Integer.parseInt(text(b, "ver")), text(b, "file"), text(b, "sha"), counts.getOrDefault(g, 0)));
    }
    return out;
  }

  public static List<KnowledgeEntry> knowledge(Store store) {
    List<KnowledgeEntry> out = new ArrayList<>();
    for (Binding b : store.select(KNOWLEDGE)) {
      out.add(new KnowledgeEntry(b.get("g").getURI(), text(b, "file"), b.get("pub").getURI(), text(b, "sha"),
          Long.parseLong(text(b, "n"))));
    }
    return out;
  }

  private static String text(Binding b, String var) {
    return b.get(var).getLiteralLexicalForm();
  }
}
