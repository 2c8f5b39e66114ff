package org.pddls.repository.internal;

import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;

/** The content model's IRIs, as declared in {@code ontologies/pddls.ttl} and described in its README. */
public final class RepoVocabulary {

  public static final String PDDLS = "uri:pddls#";
  public static final String DCTERMS = "http://purl.org/dc/terms/";
  /** Every IRI the repository mints itself starts with this. */
  public static final String BASE = "urn:pddls:repository:";

  public static final Node CATALOG = uri(BASE + "catalog");

  /** The prefixes the catalog's SPARQL queries use: {@code pddls:} and {@code dcterms:}. */
  public static final String SPARQL_PREFIXES = "PREFIX pddls: <" + PDDLS + ">\nPREFIX dcterms: <" + DCTERMS + ">\n";
  /** The catalog graph's name as a SPARQL term. */
  public static final String CATALOG_TERM = "<" + CATALOG.getURI() + ">";

  public static final Node DOMAIN_VERSION = uri(PDDLS + "DomainVersion");
  public static final Node SKILL = uri(PDDLS + "Skill");
  public static final Node KNOWLEDGE_GRAPH = uri(PDDLS + "KnowledgeGraph");
  public static final Node PARAMETER = uri(PDDLS + "SkillParameter");

  public static final Node DOMAIN_NAME = uri(PDDLS + "domainName");
  public static final Node DOMAIN_IRI = uri(PDDLS + "domainIri");
  public static final Node IN_DOMAIN = uri(PDDLS + "inDomain");
  public static final Node SKILL_IRI = uri(PDDLS + "skillIri");
  public static final Node SKILL_NAME = uri(PDDLS + "skillName");
  public static final Node VERSION = uri(PDDLS + "version");
  public static final Node FILE_NAME = uri(PDDLS + "fileName");
  public static final Node SOURCE_TEXT = uri(PDDLS + "sourceText");
  public static final Node SHA256 = uri(PDDLS + "sha256");
  public static final Node TRIPLE_COUNT = uri(PDDLS + "tripleCount");
  public static final Node REQUIRES = uri(PDDLS + "requiresPredicate");
  public static final Node ADDS = uri(PDDLS + "addsPredicate");
  public static final Node DELETES = uri(PDDLS + "deletesPredicate");
  public static final Node HAS_PARAMETER = uri(PDDLS + "parameter");
  public static final Node POSITION = uri(PDDLS + "position");
  public static final Node PARAMETER_TYPE = uri(PDDLS + "parameterType");
  public static final Node REQUIREMENT = uri(PDDLS + "requirement");
  public static final Node SUBTYPE_OF = uri(PDDLS + "subtypeOf");
  public static final Node TYPE_IRI = uri(PDDLS + "typeIri");
  public static final Node CONSTANT_TYPE = uri(PDDLS + "constantType");
  public static final Node CHANGE_STAMP = uri(PDDLS + "changeStamp");
  public static final Node PUBLISHER = uri(DCTERMS + "publisher");

  /** The publisher of content added with no {@code --publisher} and no IRI in its context. */
  public static final String UNKNOWN_PUBLISHER = BASE + "publisher:unknown";

  private RepoVocabulary() {}

  public static Node uri(String iri) {
    return NodeFactory.createURI(iri);
  }

  /** The named graph of a domain version: its content's hash, so identical content is the same graph. */
  public static Node domainGraph(String sha256) {
    return uri(BASE + "domain:" + sha256);
  }

  public static Node knowledgeGraph(String sha256) {
    return uri(BASE + "knowledge:" + sha256);
  }

  /** The catalog entry of one action of one domain version. */
  public static Node skillEntry(String sha256, String action) {
    return uri(BASE + "skill:" + sha256 + "/" + Iris.segment(action));
  }
}
