package org.pddls.jena.rdf;

/**
 * The IRIs of the PDDL and PDDLS vocabularies ({@code ontologies/pddl.ttl}, {@code ontologies/pddls.ttl})
 * and of the JSON-LD context that maps PDDL-JSON keys onto them. The namespaces are IBM's implementation's; every module names them
 * through this class.
 */
public final class PddlVocabulary {
  private PddlVocabulary() {}

  public static final String PDDL = "uri:pddl#";
  public static final String PDDLS = "uri:pddls#";

  /**
   * Where symbols that the document's context does not bind get their IRI: {@code urn:pddls:local/NAME}.
   * Such an IRI means "this document's name NAME, no global identity".
   */
  public static final String LOCAL = "urn:pddls:local/";

  /**
   * The IRI by which PDDL-JSON-LD documents name the vocabulary context. It is never fetched: the JSON-LD
   * reader serves it from the class path ({@link #CONTEXT_RESOURCE}).
   */
  public static final String CONTEXT_IRI = "uri:pddls/pddl-context.jsonld";

  public static final String CONTEXT_RESOURCE = "/org/pddls/jena/rdf/vocab/pddl-context.jsonld";

  /**
   * The IRI by which plans as JSON-LD in the reference form name their context (served from the class path
   * like {@link #CONTEXT_IRI}, from {@link #PLAN_CONTEXT_RESOURCE}).
   */
  public static final String PLAN_CONTEXT_IRI = "uri:pddls/plan-context.jsonld";

  public static final String PLAN_CONTEXT_RESOURCE = "/org/pddls/jena/rdf/vocab/plan-context.jsonld";
  public static final String PDDL_ONTOLOGY_RESOURCE = "/org/pddls/jena/rdf/vocab/pddl.ttl";
  public static final String PDDLS_ONTOLOGY_RESOURCE = "/org/pddls/jena/rdf/vocab/pddls.ttl";

  /** The documented SPARQL query: actions with an effect that deletes {@code ?predicate}. */
  public static final String ACTIONS_DELETING_QUERY_RESOURCE = "/org/pddls/jena/rdf/actions-deleting-predicate.rq";
}
