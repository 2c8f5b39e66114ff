package org.pddls.jena.rdf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.function.UnaryOperator;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.Property;
import org.apache.jena.rdf.model.Resource;
import org.apache.jena.rdf.model.ResourceFactory;
import org.apache.jena.vocabulary.RDF;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.parser.PddlParser;
import org.pddls.jena.json.PddlJson;
import org.pddls.jena.json.PddlJsonException;

/**
 * PDDL-JSON and RDF are decoded by one decoder over two node kinds: the same fault in the same construct
 * is found in both, each reported with its format's code ({@code json-...} at a line, {@code rdf-...}).
 */
class DecoderParityTest {
  private static final String DOMAIN = """
      (define (domain d) (:requirements :strips)
        (:predicates (p ?x) (q))
        (:action a :parameters (?x) :precondition (q) :effect (and (p ?x) (not (q)))))
      """;

  private static PddlDocument domain() {
    return PddlParser.create().parse(DOMAIN, "d.pddl", ErrorHandler.silent());
  }

  private static Property pddl(String local) {
    return ResourceFactory.createProperty(PddlVocabulary.PDDL + local);
  }

  /** The one node of the kind in the graph. */
  private static Resource only(Model m, String kind) {
    List<Resource> all = m.listSubjectsWithProperty(RDF.type, m.createResource(PddlVocabulary.PDDL + kind)).toList();
    assertEquals(1, all.size(), kind);
    return all.get(0);
  }

  private static String jsonCode(UnaryOperator<String> fault) {
    String text = PddlJson.create().toJson(domain());
    String bad = fault.apply(text);
    assertTrue(!bad.equals(text), "the fault was applied");
    PddlJsonException e =
        assertThrows(PddlJsonException.class, () -> PddlJson.create().read(bad, "d.json", ErrorHandler.silent()));
    assertTrue(e.line() > 0, e.getMessage());
    return e.errors().get(0).code();
  }

  private static String rdfCode(Model bad) {
    PddlRdf rdf = PddlRdf.create();
    InputException e =
        assertThrows(InputException.class, () -> rdf.fromRdf(bad, "d.ttl", ErrorHandler.silent()));
    return e.errors().get(0).code();
  }

  @ParameterizedTest(name = "{0}")
  @CsvSource({
    "an unknown effect kind, json-unknown-kind, rdf-unknown-kind",
    "an effect without a kind, json-missing-key, rdf-no-kind",
    "an action without a name, json-missing-key, rdf-missing",
  })
  void theSameFaultIsFoundInBothFormats(String fault, String jsonCode, String rdfCode) {
    Model m = PddlRdf.create().toRdf(domain());
    Resource and = only(m, "AndEffect");
    Resource action = only(m, "Action");
    switch (fault) {
      case "an unknown effect kind" -> {
        assertEquals(jsonCode, jsonCode(t -> t.replace("\"pddl:AndEffect\"", "\"pddl:Explode\"")));
        m.remove(and, RDF.type, m.createResource(PddlVocabulary.PDDL + "AndEffect"));
        m.add(and, RDF.type, m.createResource(PddlVocabulary.PDDL + "Explode"));
      }
      case "an effect without a kind" -> {
        assertEquals(jsonCode, jsonCode(t -> t.replaceFirst("\"@type\"\\s*:\\s*\"pddl:AndEffect\"\\s*,", "")));
        m.removeAll(and, RDF.type, null);
      }
      default -> {
        // The name's key misspelled: the name is missing (the misspelled key is reported after it).
        assertEquals(jsonCode, jsonCode(t -> t.replaceFirst("\"pddl:action\"(\\s*:\\s*\"a\")", "\"pddl:actoin\"$1")));
        m.removeAll(action, pddl("action"), null);
      }
    }
    assertEquals(rdfCode, rdfCode(m));
  }

  @Test
  void aContextEntryOfAnotherKindIsAnUnknownKindInBothFormats() {
    String context = "(:context p - http://ex.org/p)";
    PddlDocument d = PddlParser.create().parse(DOMAIN.replace("(:requirements :strips)",
        "(:requirements :strips) " + context), "d.pddl", ErrorHandler.silent());
    String json = PddlJson.create().toJson(d);
    PddlJsonException e = assertThrows(PddlJsonException.class, () -> PddlJson.create()
        .read(json.replace("\"pddls:TermMapping\"", "\"pddl:Atom\""), "d.json", ErrorHandler.silent()));
    assertEquals("json-unknown-kind", e.errors().get(0).code(), e.getMessage());
    Model m = PddlRdf.create().toRdf(d);
    List<Resource> entries = m.listSubjectsWithProperty(
        ResourceFactory.createProperty(PddlVocabulary.PDDLS + "term")).toList();
    assertEquals(1, entries.size());
    m.removeAll(entries.get(0), RDF.type, null);
    m.add(entries.get(0), RDF.type, m.createResource(PddlVocabulary.PDDL + "Atom"));
    assertEquals("rdf-unknown-kind", rdfCode(m));
  }
}
