package org.pddls.jena.rdf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.apache.jena.riot.Lang;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.parser.PddlParser;
import org.pddls.jena.json.PddlJson;
import org.pddls.jena.json.PddlJsonException;

/**
 * A name read from PDDL-JSON, PDDL-JSON-LD or RDF that is not one PDDL token (here one that closes the
 * object list and writes its own {@code :init} and {@code :goal}) is refused where it is read, with its
 * JSON pointer or RDF node, so that no PDDL text is ever written from it.
 */
class NameInjectionTest {
  private static final String PROBLEM = """
      (define (problem p) (:domain d)
        (:requirements :strips :negative-preconditions)
        (:objects b1 b2)
        (:init (on b1 b2))
        (:goal (and (on b2 b1) (not (on b1 b2)))))
      """;

  private static final String EVIL = "b1)\n(:init (evil))\n(:goal (and";

  private static PddlDocument problem() {
    return PddlParser.create().parse(PROBLEM, "p.pddl", ErrorHandler.silent());
  }

  private static String jsonString(String s) {
    return "\"" + s.replace("\\", "\\\\").replace("\"", "\\\"").replace("\n", "\\n") + "\"";
  }

  @ParameterizedTest(name = "{0}")
  @ValueSource(strings = {"json", "jsonld"})
  void jsonNamesThatAreNoPddlTokenAreRefusedAtTheirPointer(String format, @TempDir Path dir) throws IOException {
    String text = format.equals("json")
        ? PddlJson.create().toJson(problem())
        : PddlRdf.create().toJsonLdText(problem());
    // The first object declaration's name.
    String bad = text.replaceFirst("\"pddl:object\": \"b1\"", "\"pddl:object\": " + jsonString(EVIL).replace("\\", "\\\\"));
    assertTrue(!bad.equals(text), "the declaration was found");
    Path file = dir.resolve("p." + format);
    Files.writeString(file, bad);
    PddlJsonException e = assertThrows(PddlJsonException.class,
        () -> PddlJson.create().read(file, ErrorHandler.silent()));
    Diagnostic d = e.errors().get(0);
    assertEquals("json-bad-name", d.code(), e.getMessage());
    assertTrue(d.message().contains("/pddl:objects/0/pddl:object"), d.message());
    assertTrue(d.message().contains("\\n"), "the line ends are shown escaped: " + d.message());
    assertTrue(e.line() > 0, "located at a line: " + e.getMessage());
  }

  @Test
  void everyKindOfStringIsChecked() {
    String json = PddlJson.create().toJson(problem());
    String[][] cases = {
      {"\"pddl:predicate\": \"on\"", "\"pddl:predicate\": \"on (x)\""},
      {"\"pddl:problem\": \"p\"", "\"pddl:problem\": \"p)\""},
      {"\"pddl:domain\": \"d\"", "\"pddl:domain\": \"d ; c\""},
      {"\":strips\"", "\":strips)\""},
      {"\"b2\"", "\"12\""},
    };
    for (String[] c : cases) {
      String bad = json.replaceFirst(java.util.regex.Pattern.quote(c[0]), java.util.regex.Matcher.quoteReplacement(c[1]));
      assertTrue(!bad.equals(json), c[0]);
      PddlJsonException e = assertThrows(PddlJsonException.class,
          () -> PddlJson.create().read(bad, "p.json", ErrorHandler.silent()), c[1]);
      assertEquals("json-bad-name", e.errors().get(0).code(), e.getMessage());
    }
  }

  @ParameterizedTest(name = "{0}")
  @ValueSource(strings = {"TTL", "N-Triples"})
  void rdfNamesThatAreNoPddlTokenAreRefusedAtTheirNode(String langName, @TempDir Path dir) throws IOException {
    Lang lang = langName.equals("TTL") ? Lang.TURTLE : Lang.NTRIPLES;
    PddlRdf rdf = PddlRdf.create();
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    rdf.writeRdf(rdf.toRdf(problem()), lang, out);
    String text = out.toString(StandardCharsets.UTF_8);
    String literal = "\"" + EVIL.replace("\n", "\\n") + "\"";
    String bad = text.replace("\"b1\"", literal);
    assertTrue(!bad.equals(text), "the name literal was found");
    Path file = dir.resolve(lang == Lang.TURTLE ? "p.ttl" : "p.nt");
    Files.writeString(file, bad);
    InputException e = assertThrows(InputException.class,
        () -> rdf.fromRdf(rdf.readRdf(file, lang, ErrorHandler.silent()), file.toString(), ErrorHandler.silent()));
    Diagnostic d = e.errors().get(0);
    assertEquals("rdf-bad-name", d.code(), e.getMessage());
    assertTrue(d.message().contains("<urn:pddls:local/b1>"), "names the node: " + d.message());
  }

  @Test
  void rdfVariablesAreChecked(@TempDir Path dir) throws IOException {
    String domain = "(define (domain d) (:predicates (on ?x ?y)))";
    PddlDocument doc = PddlParser.create().parse(domain, "d.pddl", ErrorHandler.silent());
    PddlRdf rdf = PddlRdf.create();
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    rdf.writeRdf(rdf.toRdf(doc), Lang.TURTLE, out);
    String bad = out.toString(StandardCharsets.UTF_8).replace("\"?x\"", "\"?x) (:action a\"");
    Path file = dir.resolve("d.ttl");
    Files.writeString(file, bad);
    InputException e = assertThrows(InputException.class,
        () -> rdf.fromRdf(rdf.readRdf(file, Lang.TURTLE, ErrorHandler.silent()), file.toString(), ErrorHandler.silent()));
    assertEquals("rdf-bad-name", e.errors().get(0).code(), e.getMessage());
    assertTrue(e.errors().get(0).message().contains("blank node"), e.getMessage());
  }

  /**
   * A number read from PDDL-JSON or RDF is a plain decimal, as PDDL text writes it: an exponent
   * ({@code 1e999999999} would be written as a billion digits) or text around the digits is refused.
   */
  @ParameterizedTest(name = "{0}")
  @ValueSource(strings = {"1e999999999", "2.5E+3", "1) (:goal (evil", "NaN", "0x10"})
  void numbersThatAreNoPddlNumberAreRefused(String value, @TempDir Path dir) throws IOException {
    String problem = "(define (problem p) (:domain d) (:objects a) (:init (= (f a) 3.5)) (:goal (= (f a) 1)))";
    PddlDocument doc = PddlParser.create().parse(problem, "p.pddl", ErrorHandler.silent());
    String json = PddlJson.create().toJson(doc);
    String bad = json.replace("\"3.5\"", jsonString(value));
    assertTrue(!bad.equals(json), "the number was found");
    PddlJsonException e = assertThrows(PddlJsonException.class,
        () -> PddlJson.create().read(bad, "p.json", ErrorHandler.silent()));
    assertEquals("json-wrong-shape", e.errors().get(0).code(), e.getMessage());
    PddlRdf rdf = PddlRdf.create();
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    rdf.writeRdf(rdf.toRdf(doc), Lang.TURTLE, out);
    String turtle = out.toString(StandardCharsets.UTF_8);
    String badTurtle = turtle.replaceFirst("\"?3\\.5\"?(\\^\\^\\S+)?", java.util.regex.Matcher.quoteReplacement(
        "\"" + value + "\"^^<http://www.w3.org/2001/XMLSchema#decimal>"));
    assertTrue(!badTurtle.equals(turtle), "the number was found in " + turtle);
    Path file = Files.writeString(dir.resolve("p.ttl"), badTurtle);
    InputException r = assertThrows(InputException.class,
        () -> rdf.fromRdf(rdf.readRdf(file, Lang.TURTLE, ErrorHandler.silent()), file.toString(), ErrorHandler.silent()));
    assertEquals("rdf-wrong-shape", r.errors().get(0).code(), r.getMessage());
  }

  @Test
  void plainDecimalsStillRead() {
    assertEquals(new java.math.BigDecimal("1.50"), org.pddls.core.model.NumberLiteral.parseDecimal("+1.50").orElseThrow());
    assertEquals(new java.math.BigDecimal("-.5"), org.pddls.core.model.NumberLiteral.parseDecimal("-.5").orElseThrow());
  }
}
