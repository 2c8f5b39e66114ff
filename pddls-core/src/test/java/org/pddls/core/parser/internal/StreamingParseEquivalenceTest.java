package org.pddls.core.parser.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;

import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.antlr.v4.runtime.CharStreams;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.PddlsException;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.parser.ParserSettings;
import org.pddls.core.testing.Corpus;

/**
 * The streaming parse must be invisible: for every input, the parser (streaming first) gives the same model
 * — positions included, as far as the records' text shows them — and the same diagnostics in the same order
 * as the classic whole-file parse alone. And it must actually be used: it never gives up on a corpus file.
 */
class StreamingParseEquivalenceTest {

  private static final ParserSettings LENIENT = ParserSettings.DEFAULT;
  private static final ParserSettings STRICT = ParserSettings.builder().strict(true).build();

  @TestFactory
  Stream<DynamicTest> corpusFilesStreamAndMatchTheClassicParse() throws IOException {
    List<Path> files = Corpus.pddlFiles();
    return files.stream()
        .map(
            file ->
                DynamicTest.dynamicTest(
                    Corpus.name(file),
                    () -> {
                      String text = Files.readString(file, StandardCharsets.UTF_8);
                      assertNotNull(streamed(text, file.toString()), "the streaming parse gave up");
                      assertSameOutcome(text, file.toString(), LENIENT);
                    }));
  }

  @TestFactory
  Stream<DynamicTest> negativeFilesReportTheSameDiagnostics() throws IOException, URISyntaxException {
    Path folder = Path.of(getClass().getResource("/parser/negative/").toURI());
    List<Path> files;
    try (Stream<Path> list = Files.list(folder)) {
      files = list.filter(p -> p.toString().endsWith(".pddl")).sorted().toList();
    }
    return files.stream()
        .map(
            file ->
                DynamicTest.dynamicTest(
                    file.getFileName().toString(),
                    () -> assertSameOutcome(Files.readString(file, StandardCharsets.UTF_8), file.toString(), LENIENT)));
  }

  /** Quirks, duplicates and the fast paths' edge cases, lenient and strict. */
  @ParameterizedTest
  @ValueSource(
      strings = {
        "(define (problem p) (:domain d) (:objects a b - t - u c) (:init (at a b) (at) (not (p a)) (= (f a) 2)"
            + " (at 5 (p a)) (at 5.5 (not (p b))) (= f -1)) (:goal (and)))",
        "(define (problem p) (:domain d) (:init (p)) (:objects a) (:init (q a) (= (f) (+ 1 2))) (:goal (p)))",
        "(define (problem p) (:domain d) (:objects - t a - (either t u) b - t) (:init) (:goal ()))",
        "(define (problem p) (:init (p)) (:goal (p)))",
        "(define (problem p) (:domain d) (:OBJECTS a - t) (:INIT (P A) (Not (Q a))) (:objects b)"
            + " (:metric minimize (total-cost)) (:length (:serial 3)))",
        "(define (domain d) (:constants - t c) (:types a b - c) (:predicates (p ?x - a))"
            + " (:types z) (:action go :parameters (?x) :precondition (p ?x) :effect (not (p ?x))))",
        "(define (domain d) (:types a - (either b c)) (:constants k l) (:requirements :strips)"
            + " (:functions (f) - number (g ?x)))",
        "(define (problem p) (:domain d) (:init (at start end) (and a)))",
        "(define (problem p) (:domain d) (:init (p a) q))",
        "(define (problem p) (:domain d) (:init (p a)) extra)",
        "(define (problem p) (:domain d) (:init (p a))) (x)",
        "(define (problem p) (:domain d) (:init (p a) (p $)))",
        "(define (problem p) (:domain d) (:init (p a) (p b)",
        "(define (problem p) (:domain d) (:init (p (a))))",
        "(define (problem p) (:domain d) (:objects a b - ) (:init (p a)))",
        "(define (domain d) (:action a :effect (and (p) :precondition (q))))",
        "(define (problem p) (:domain d) (:context (ex - <http://example.org/>) \"ctx.jsonld\") (:init (p a)))",
        "(define (problem p) (:domain d) (:init (p a)) (:init (q b) (= (f) 1)) (:goal (p a)))",
        "(define (problem p) (:domain d) (:init (= (f) 3) (= (at a b) -1.5) (= (f a) b) (= (f ?x) 1) (= (f (g)) 2)))",
      })
  void inlineInputsReportTheSameDiagnostics(String text) {
    assertSameOutcome(text, "inline.pddl", LENIENT);
    assertSameOutcome(text, "inline.pddl", STRICT);
  }

  private static void assertSameOutcome(String text, String name, ParserSettings settings) {
    Outcome viaParser = outcome(() -> new ParserEngine(settings), text, name, false);
    Outcome classic = outcome(() -> new ParserEngine(settings), text, name, true);
    assertEquals(classic.diagnostics, viaParser.diagnostics, "diagnostics");
    assertEquals(classic.model, viaParser.model, "model");
  }

  private record Outcome(List<String> diagnostics, String model) {}

  private static Outcome outcome(
      java.util.function.Supplier<ParserEngine> engine, String text, String name, boolean classicOnly) {
    List<String> diagnostics = new ArrayList<>();
    String model;
    try {
      PddlDocument d =
          classicOnly
              ? engine.get().parseClassic(text, name, x -> diagnostics.add(format(x)))
              : engine.get().parse(text, name, x -> diagnostics.add(format(x)));
      model = d.toString();
    } catch (PddlsException e) {
      model = "failed: " + e.getClass().getSimpleName();
    }
    return new Outcome(diagnostics, model);
  }

  private static String format(Diagnostic d) {
    return d.format() + " [" + d.span().endLine() + ":" + d.span().endColumn() + "]";
  }

  private static PddlDocument streamed(String text, String name) {
    return new StreamingParse(CharStreams.fromString(text, name), text, new Spans(name), LENIENT).parse();
  }
}
