package org.pddls.jena.rdf.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.pddls.jena.json.internal.Keys.CONTEXT;
import static org.pddls.jena.json.internal.Keys.NAME;
import static org.pddls.jena.json.internal.Keys.OBJECT;
import static org.pddls.jena.json.internal.Keys.TYPE_NAME;

import com.apicatalog.jsonld.JsonLd;
import com.apicatalog.jsonld.JsonLdError;
import com.apicatalog.jsonld.JsonLdOptions;
import com.apicatalog.jsonld.document.JsonDocument;
import jakarta.json.JsonArray;
import jakarta.json.JsonObject;
import jakarta.json.JsonString;
import jakarta.json.JsonValue;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.apache.jena.graph.Node;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.parser.PddlParser;
import org.pddls.jena.json.Examples;
import org.pddls.jena.json.Jsons;

/**
 * The names' IRIs from the vocabulary context processed once ({@link NameIris.Expander}, one for all
 * documents, in turn) are, name by name, those a fresh JSON-LD processor gives the probe with the whole
 * reference-form {@code @context}, on the scenarios, IBM's inputs and every domain and problem of the IPC
 * corpus (where present), and on documents whose context reaches what those do not.
 */
class NameIrisTest {

  private static final NameIris.Expander SHARED = new NameIris.Expander(new ClasspathContextLoader(null));

  @Test
  void oneExpanderGivesWhatAFreshProcessorGivesTheWholeContext() throws Exception {
    List<PddlDocument> docs = new ArrayList<>();
    for (Path input : Examples.exampleFiles()) {
      docs.add(Examples.parse(input));
    }
    if (Examples.corpusPresent()) {
      for (Path input : Examples.corpusFiles()) {
        docs.add(Examples.parse(input));
      }
    } else {
      System.out.println("IPC corpus absent (system property pddls.corpus): scenarios and IBM's inputs only");
    }
    for (String text : List.of(
        "(define (domain v) (:context @vocab - http://ex.org/v/ @language - de s - http://ex.org/s#"
            + " item - s:Item pddl - uri:other#) (:types item) (:predicates (p ?x - item))"
            + " (:action a :parameters (?x - item) :precondition (p ?x) :effect (not (p ?x))))",
        "(define (problem q) (:domain v) (:context @base - http://ex.org/base/ x1 - http://ex.org/x1)"
            + " (:objects x1 x2 - item) (:init (p x1)) (:goal (p x2)))",
        "(define (problem bare) (:domain v) (:objects a) (:init) (:goal (p a)))")) {
      docs.add(PddlParser.create().parse(text, "made.pddls", ErrorHandler.silent()));
    }
    assertTrue(docs.size() > 5, "the scenarios are there");
    List<String> differences = new ArrayList<>();
    for (PddlDocument doc : docs) {
      GraphWriter.Symbols symbols = GraphWriter.symbols(doc);
      NameIris shared = SHARED.of(doc, symbols.instance(), symbols.vocabulary());
      Map<String, Object> expected = wholeContext(doc, symbols);
      Map<String, Object> got = Map.of("instance", shared.instanceIris(), "vocabulary", shared.vocabularyIris(),
          "language", String.valueOf(shared.language()));
      if (!expected.equals(got)) {
        differences.add(doc.span().file() + " " + doc.name() + ": " + got + " against " + expected);
      }
    }
    System.out.println("names' IRIs of " + docs.size() + " documents: " + (docs.size() - differences.size())
        + " as a fresh processor gives them");
    assertEquals(List.of(), differences);
  }

  @Test
  void twoDocumentsGetDistinctBlankNodes() {
    PddlDocument doc = PddlParser.create().parse(
        "(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) :precondition (p ?x)"
            + " :effect (not (p ?x))))", "d.pddls", ErrorHandler.silent());
    Set<Node> first = blankNodes(doc);
    Set<Node> second = blankNodes(doc);
    assertTrue(first.size() > 5, "the domain has blank nodes: " + first.size());
    assertEquals(first.size(), second.size());
    assertTrue(first.stream().noneMatch(second::contains), "no blank node of one write in the other");
  }

  private static Set<Node> blankNodes(PddlDocument doc) {
    GraphWriter.Symbols symbols = GraphWriter.symbols(doc);
    Set<Node> out = new HashSet<>();
    try {
      GraphWriter.write(doc, symbols, SHARED.of(doc, symbols.instance(), symbols.vocabulary()), t -> {
        for (Node n : List.of(t.getSubject(), t.getObject())) {
          if (n.isBlank()) {
            out.add(n);
          }
        }
      });
    } catch (NameIris.ExpansionException e) {
      throw new AssertionError(e);
    }
    return out;
  }

  /** The reference: the probe with the whole {@code @context} array, expanded by a processor of its own. */
  private static Map<String, Object> wholeContext(PddlDocument doc, GraphWriter.Symbols symbols)
      throws JsonLdError {
    var probe = Jsons.PROVIDER.createObjectBuilder().add(CONTEXT, JsonLdDocuments.context(doc)).add(NAME, "probe");
    if (!symbols.instance().isEmpty()) {
      probe.add(OBJECT, Jsons.PROVIDER.createArrayBuilder(symbols.instance()));
    }
    if (!symbols.vocabulary().isEmpty()) {
      probe.add(TYPE_NAME, Jsons.PROVIDER.createArrayBuilder(symbols.vocabulary()));
    }
    JsonArray expanded = JsonLd.expand(JsonDocument.of(probe.build()))
        .options(new JsonLdOptions(new ClasspathContextLoader(null))).get();
    JsonObject node = expanded.isEmpty() ? JsonValue.EMPTY_JSON_OBJECT : expanded.getJsonObject(0);
    String language = null;
    if (node.get(Terms.expand(NAME)) instanceof JsonArray values && !values.isEmpty()
        && values.get(0) instanceof JsonObject value && value.get("@language") instanceof JsonString s) {
      language = s.getString();
    }
    return Map.of("instance", iris(node, OBJECT, List.copyOf(symbols.instance())),
        "vocabulary", iris(node, TYPE_NAME, List.copyOf(symbols.vocabulary())), "language", String.valueOf(language));
  }

  private static Map<String, String> iris(JsonObject node, String key, List<String> names) {
    Map<String, String> out = new LinkedHashMap<>();
    JsonArray values = node.get(Terms.expand(key)) instanceof JsonArray a ? a : JsonValue.EMPTY_JSON_ARRAY;
    for (int i = 0; i < names.size(); i++) {
      JsonValue id = i < values.size() && values.get(i) instanceof JsonObject o ? o.get("@id") : null;
      out.put(names.get(i), id instanceof JsonString s ? s.getString() : null);
    }
    return out;
  }
}
