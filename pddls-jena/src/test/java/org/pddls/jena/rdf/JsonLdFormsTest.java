package org.pddls.jena.rdf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.apache.jena.rdf.model.Model;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.parser.PddlParser;
import org.pddls.jena.json.Examples;
import org.pddls.jena.json.PddlJson;

/**
 * The embedded and the reference JSON-LD forms: the same graph, both read back by the JSON-LD reader (the
 * reference form is what older files hold), and names that collide with the vocabulary's prefixes or end
 * in a gen-delim do not change the graph.
 */
class JsonLdFormsTest {
  private static final PddlRdf RDF = PddlRdf.create();

  private static void sameGraphAndReadBack(PddlDocument doc, String label) {
    Model expected = RDF.toRdf(doc);
    for (JsonLdContextForm form : JsonLdContextForm.values()) {
      String text = RDF.toJsonLdText(doc, form);
      Model graph = RDF.jsonLdToRdf(text, label + "." + form, ErrorHandler.silent());
      assertTrue(expected.isIsomorphicWith(graph), label + " " + form + " gives the Turtle graph");
      assertEquals(doc, PddlJson.create().read(text, label + ".jsonld", ErrorHandler.silent()),
          label + " " + form + " read back");
    }
  }

  @Test
  void bothFormsGiveOneGraphAndReadBack() {
    List<Path> files = Examples.exampleFiles();
    Assumptions.assumeFalse(files.isEmpty(), "no scenarios found: skipped");
    for (Path f : files) {
      sameGraphAndReadBack(Examples.parse(f), Examples.label(f));
    }
  }

  @Test
  void theEmbeddedFormFetchesNothingAndNamesNoRemoteContext() {
    PddlDocument doc = PddlParser.create().parse("(define (domain d) (:predicates (p)))", "d.pddl", ErrorHandler.silent());
    String text = RDF.toJsonLdText(doc);
    assertFalse(text.contains(PddlVocabulary.CONTEXT_IRI), text);
    assertTrue(RDF.toJsonLdText(doc, JsonLdContextForm.REFERENCE).contains(PddlVocabulary.CONTEXT_IRI));
  }

  @Test
  void namesLikeThePrefixesOrBoundToPrefixLikeIrisKeepTheirIris() {
    String domain = """
        (define (domain pddl)
          (:context uri - http://ex.org/u/  xsd - http://ex.org/x#  @vocab - uri:ex/)
          (:types pddls xsd)
          (:constants uri - pddls)
          (:predicates (pddl ?a - xsd) (uri ?b)))
        """;
    sameGraphAndReadBack(PddlParser.create().parse(domain, "d.pddls", ErrorHandler.silent()), "prefix-names");
  }

  @Test
  void aDocumentBaseKeepsInstanceAndVocabularyNamesApart() {
    String problem = """
        (define (problem p) (:domain d)
          (:context @base - http://ex.org/things/)
          (:objects block - block)
          (:init (on block block)))
        """;
    PddlDocument doc = PddlParser.create().parse(problem, "p.pddls", ErrorHandler.silent());
    // block is an object and a type: with @base the reference form gives it two IRIs; the embedded form
    // binds the name once (its instance IRI), a documented limit. Reading back is unaffected.
    assertEquals(doc, PddlJson.create().read(RDF.toJsonLdText(doc), "p.jsonld", ErrorHandler.silent()));
    Model graph = RDF.jsonLdToRdf(RDF.toJsonLdText(doc), "p.jsonld", ErrorHandler.silent());
    assertTrue(graph.containsResource(graph.createResource("http://ex.org/things/block")), "the instance IRI");
  }
}
