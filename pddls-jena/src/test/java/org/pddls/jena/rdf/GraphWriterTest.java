package org.pddls.jena.rdf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.ModelFactory;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.parser.PddlParser;
import org.pddls.jena.json.Examples;
import org.pddls.jena.rdf.internal.ClasspathContextLoader;
import org.pddls.jena.rdf.internal.GraphWriter;
import org.pddls.jena.rdf.internal.NameIris;

/**
 * The RDF written straight from the model is the graph the document's PDDL-JSON-LD expands to (Titanium),
 * isomorphic, for every domain and problem of the IPC corpus ({@code pddls.corpus}; skipped with a message
 * where absent), IBM's inputs and the scenarios, and for documents made to reach what the corpus does not
 * (a context's {@code @language}, {@code @base} and {@code @vocab}; numbers, metric, length, timed
 * literals, preferences, modal constraints, durative actions, derived predicates, either types).
 */
class GraphWriterTest {
  private static final PddlRdf RDF = PddlRdf.create();
  /** One expander for every document, as a PddlRdf has: no document may change what the next one gets. */
  private static final NameIris.Expander NAMES = new NameIris.Expander(new ClasspathContextLoader(null));

  @Test
  void corpusAndScenariosGiveTheJsonLdGraph() {
    List<Path> inputs = new ArrayList<>(Examples.exampleFiles());
    if (Examples.corpusPresent()) {
      inputs.addAll(Examples.corpusFiles());
    } else {
      System.out.println("IPC corpus absent (system property pddls.corpus): scenarios and IBM's inputs only");
    }
    assertTrue(inputs.size() > 5, "the scenarios are there: " + inputs);
    List<String> failures = new ArrayList<>();
    for (Path input : inputs) {
      String difference = difference(Examples.parse(input));
      if (difference != null) {
        failures.add(Examples.label(input) + ": " + difference);
      }
    }
    System.out.println("direct RDF of " + inputs.size() + " documents: " + (inputs.size() - failures.size())
        + " isomorphic to their JSON-LD expansion");
    assertEquals(List.of(), failures);
  }

  @ParameterizedTest
  @ValueSource(strings = {
      """
      (define (domain lang)
        (:requirements :strips :typing :fluents :durative-actions :derived-predicates :equality)
        (:context @language - en @vocab - http://ex.org/v/ s - http://ex.org/shared# item - s:Item
          pddl - uri:pddl cell - http://ex.org/cell#)
        (:types item box - item crate - (either item box))
        (:constants c1 - box c2 - (either item box))
        (:predicates (p ?x - item) (q ?x - (either item box)) (at ?x))
        (:functions (f ?x) - number (g) - item)
        (:derived (r ?x - item) (and (p ?x) (not (= ?x c1))))
        (:action a :parameters (?x - item ?y)
          :precondition (and (p ?x) (or (q ?y) (imply (p ?y) (exists (?z - box) (q ?z))))
                             (forall (?w) (p ?w)) (>= (f ?x) 1.50) (= ?x ?y) (= (g) c1))
          :effect (and (q ?x) (not (p ?x)) (increase (f ?x) (* 2 (f ?y))) (assign (g) c2)
                       (forall (?v - box) (when (q ?v) (decrease (f ?v) 0.5)))))
        (:durative-action d :parameters (?x - item) :duration (= ?duration 3)
          :condition (and (at start (p ?x)) (over all (q ?x)))
          :effect (and (at start (not (p ?x))) (at end (q ?x)) (at end (increase (f ?x) (* #t 1))))))
      """,
      """
      (define (problem p1)
        (:domain lang)
        (:context @language - en @base - http://ex.org/base/ @vocab - http://ex.org/vocab/ x1 - http://ex.org/x1)
        (:requirements :strips :fluents :timed-initial-literals :preferences :constraints)
        (:objects x1 x2 - item)
        (:init (p x1) (= (f x1) 2.50) (= (g) x2) (at 10.5 (q x2)) (not (p x2)))
        (:goal (and (q x1) (preference pref1 (p x2)) (> (f x1) (+ (f x2) 1)) (= x1 x2)))
        (:constraints (and (always (p x1)) (within 5 (q x2)) (at end (q x1)) (sometime-after (p x1) (q x2))))
        (:metric minimize (+ (total-time) (* 2 (is-violated pref1))))
        (:length (:serial 10) (:parallel 4)))
      """,
      """
      (define (problem empty-context)
        (:domain d)
        (:context)
        (:objects a)
        (:init)
        (:goal (and)))
      """,
      """
      (define (problem no-context) (:domain d) (:objects a b) (:init (p a b)) (:goal (not (p b a)))
        (:metric maximize (f a)))
      """})
  void madeDocumentsGiveTheJsonLdGraph(String text) {
    PddlDocument doc = PddlParser.create().parse(text, "made.pddls", ErrorHandler.silent());
    assertEquals(null, difference(doc));
  }

  /** Null when the direct graph is the JSON-LD one; else what differs. */
  private static String difference(PddlDocument doc) {
    Model direct = ModelFactory.createDefaultModel();
    GraphWriter.Symbols symbols = GraphWriter.symbols(doc);
    try {
      NameIris iris = NAMES.of(doc, symbols.instance(), symbols.vocabulary());
      assertTrue(iris.allAbsolute(NAMES.uriValidation()), "every name has an absolute IRI");
      GraphWriter.write(doc, symbols, iris, direct.getGraph()::add);
    } catch (NameIris.ExpansionException e) {
      return "the names do not expand: " + e.getMessage();
    }
    Model jsonLd = RDF.toRdfThroughJsonLd(doc);
    if (direct.isIsomorphicWith(jsonLd)) {
      Model written = RDF.toRdf(doc);
      assertTrue(written.isIsomorphicWith(jsonLd), "toRdf writes the direct graph");
      assertEquals(jsonLd.getNsPrefixMap(), written.getNsPrefixMap(), "Turtle's prefixes are the JSON-LD reader's");
      return null;
    }
    Model extra = direct.difference(jsonLd);
    Model missing = jsonLd.difference(direct);
    return direct.size() + " triples, JSON-LD " + jsonLd.size() + "; only direct: "
        + (extra.isEmpty() ? "none" : extra.listStatements().toList().subList(0, Math.min(3, (int) extra.size())))
        + "; only JSON-LD: "
        + (missing.isEmpty() ? "none" : missing.listStatements().toList().subList(0, Math.min(3, (int) missing.size())));
  }
}
