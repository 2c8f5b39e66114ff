package org.pddls.jena.rdf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.apache.jena.query.ParameterizedSparqlString;
import org.apache.jena.query.QueryExecution;
import org.apache.jena.query.QueryExecutionFactory;
import org.apache.jena.query.QuerySolution;
import org.apache.jena.query.ResultSet;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.Resource;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.parser.PddlParser;

/** What the RDF of a document means: IRIs from the :context through JSON-LD expansion, and the query on it. */
class RdfMeaningTest {
  private static final PddlRdf RDF = PddlRdf.create();

  private static final String DOMAIN =
      """
      (define (domain planners-demo2)
        (:requirements :strips :typing)
        (:context
          clear - uri:cril/action/clear
          available - uri:cril/action/available
          pick-n-insert - uri:cril/action/pick-n-insert)
        (:types pillar hole)
        (:predicates (clear ?h - hole) (available ?p - pillar) (insertable ?p - pillar ?h - hole))
        (:action pick-n-insert
          :parameters (?p - pillar ?h - hole)
          :precondition (and (available ?p) (clear ?h) (insertable ?p ?h))
          :effect (and (not (available ?p)) (not (clear ?h))))
        (:action put-back
          :parameters (?p - pillar ?h - hole)
          :precondition (insertable ?p ?h)
          :effect (forall (?q - pillar) (when (available ?q) (and (not (insertable ?q ?h)) (available ?p))))))
      """;

  private static Model rdf(String pddls) {
    PddlDocument d = PddlParser.create().parse(pddls, "test.pddls", ErrorHandler.silent());
    return RDF.toRdf(d);
  }

  private static String query() throws Exception {
    try (var in = PddlRdf.class.getResourceAsStream(PddlVocabulary.ACTIONS_DELETING_QUERY_RESOURCE)) {
      return new String(in.readAllBytes(), java.nio.charset.StandardCharsets.UTF_8);
    }
  }

  /** The documented query finds, by predicate IRI, the actions that delete it, at any effect depth. */
  @ParameterizedTest
  @CsvSource({
    "uri:cril/action/available, pick-n-insert",
    "uri:cril/action/clear, pick-n-insert",
    "urn:pddls:local/insertable, put-back",
    "urn:pddls:local/pillar, ''",
  })
  void actionsDeletingPredicate(String predicate, String expected) throws Exception {
    Model m = rdf(DOMAIN);
    ParameterizedSparqlString q = new ParameterizedSparqlString(query());
    q.setIri("predicate", predicate);
    Set<String> names = new TreeSet<>();
    try (QueryExecution ex = QueryExecutionFactory.create(q.asQuery(), m)) {
      ResultSet rs = ex.execSelect();
      while (rs.hasNext()) {
        QuerySolution s = rs.next();
        names.add(s.getLiteral("name").getString());
      }
    }
    assertEquals(expected.isEmpty() ? Set.of() : Set.of(expected.split(" ")), names);
  }

  @Test
  void boundNamesAreTheirIrisAndCarryTheirNames() {
    Model m = rdf(DOMAIN);
    Resource available = m.createResource("uri:cril/action/available");
    assertTrue(m.contains(null, m.createProperty(PddlVocabulary.PDDL + "predicate"), available));
    assertEquals("available", available.getProperty(m.createProperty(PddlVocabulary.PDDL + "name")).getString());
    assertTrue(m.contains(null, m.createProperty(PddlVocabulary.PDDL + "action"),
        m.createResource("uri:cril/action/pick-n-insert")));
  }

  @Test
  void unboundNamesAreLocalIris() {
    Model m = rdf(DOMAIN);
    assertTrue(m.contains(null, m.createProperty(PddlVocabulary.PDDL + "predicate"),
        m.createResource(PddlVocabulary.LOCAL + "insertable")));
    assertTrue(m.contains(null, m.createProperty(PddlVocabulary.PDDL + "domain"),
        m.createResource(PddlVocabulary.LOCAL + "planners-demo2")));
    assertFalse(m.listSubjects().toList().stream().anyMatch(r -> r.isURIResource() && r.getURI().startsWith("file:")));
  }

  /**
   * JSON-LD's rules, not ours: {@code @base} gives instance names (domain, objects) IRIs but not vocabulary
   * names (predicates, types, actions), {@code @vocab} gives both, a compact IRI uses its prefix, and a
   * document's term {@code pddl} does not capture the vocabulary's keys.
   */
  @ParameterizedTest
  @CsvSource(delimiter = '|', value = {
    "@base - http://ex.org/b/ | pddl:domain | http://ex.org/b/d",
    "@base - http://ex.org/b/ | pddl:predicate | urn:pddls:local/p",
    "@vocab - http://ex.org/v# | pddl:predicate | http://ex.org/v#p",
    "@vocab - http://ex.org/v# | pddl:domain | http://ex.org/v#d",
    "k - http://ex.org/k# p - k:P | pddl:predicate | http://ex.org/k#P",
    "pddl - uri:pddl p - uri:x/p | pddl:predicate | uri:x/p",
  })
  void jsonLdRulesGiveTheIris(String context, String property, String iri) {
    String text = "(define (domain d) (:requirements :strips) (:context " + context + ") (:predicates (p))"
        + " (:action a :parameters () :precondition (p) :effect (not (p))))";
    Model m = rdf(text);
    List<Resource> objects =
        m.listObjectsOfProperty(m.createProperty(PddlVocabulary.PDDL + property.substring(5))).toList().stream()
            .map(n -> n.asResource()).toList();
    assertTrue(objects.contains(m.createResource(iri)), objects.toString());
  }
}
