package org.pddls.reasoning.kb;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.core.diag.ErrorHandler;

class KnowledgeFormatsTest {

  @ParameterizedTest(name = "{0} is read as {1}")
  @CsvSource({
    "formats/mini.ttl, TURTLE",
    "formats/mini.nt, N_TRIPLES",
    "formats/mini.rdf, RDF_XML",
    "formats/mini.jsonld, JSON_LD",
    "formats/mini.ofn, OWL_FUNCTIONAL",
    "formats/mini.omn, MANCHESTER",
    "formats/mini.owx, OWL_XML",
    "formats/mini-rdfxml.owl, RDF_XML",
    "formats/mini-functional.owl, OWL_FUNCTIONAL",
    "formats/mini-owlxml.owl, OWL_XML",
  })
  void eachFormatLoadsTheSameAssertion(String file, KnowledgeFormat format) {
    KnowledgeBase kb = KnowledgeBase.builder().add(KbFixtures.file(file)).build(ErrorHandler.silent());
    assertTrue(kb.graph().contains(KbFixtures.A_IS_C), () -> "missing ex:a a ex:C in " + kb.graph());
    assertEquals(format, kb.sources().get(0).format());
  }

  @ParameterizedTest(name = "text sniffed as {1}")
  @CsvSource(
      delimiter = '|',
      value = {
        "@prefix ex: <http://example.org/kb#> . ex:a a ex:C .|TURTLE",
        "PREFIX ex: <http://example.org/kb#> ex:a a ex:C .|TURTLE",
        "<http://example.org/kb#a> <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> <http://example.org/kb#C> .|N_TRIPLES",
        "{\"@id\": \"http://example.org/kb#a\", \"@type\": \"http://example.org/kb#C\"}|JSON_LD",
        "Prefix(ex:=<http://example.org/kb#>) Ontology(ClassAssertion(ex:C ex:a))|OWL_FUNCTIONAL",
        "Prefix: ex: <http://example.org/kb#> Class: ex:C Individual: ex:a Types: ex:C|MANCHESTER",
      })
  void contentTellsTheFormat(String text, KnowledgeFormat format) {
    KnowledgeBase kb = KnowledgeBase.builder().add("inline", text, null, null).build(ErrorHandler.silent());
    assertEquals(format, kb.sources().get(0).format());
    assertTrue(kb.graph().contains(KbFixtures.A_IS_C), () -> "missing ex:a a ex:C in " + kb.graph());
  }
}
