package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

class ConvertCommandTest {

  @TempDir Path dir;

  @ParameterizedTest
  @ValueSource(strings = {"pegs-and-holes/domain.pddls", "pegs-and-holes/problem.pddls", "stacking/domain.pddls", "stacking/problem.pddls"})
  void toPddlsKeepsTheContextAndChecksAgain(String scenarioFile) throws IOException {
    CliRun r = CliRun.run("convert", fixture(scenarioFile), "--to", "pddls");
    assertEquals(0, r.exitCode(), r::toString);
    assertTrue(r.out().toLowerCase(Locale.ROOT).contains("(:context"), r::toString);
    assertEquals("", r.err(), r::toString);
    assertWrittenTextChecks(scenarioFile, r.out(), ".pddls");
  }

  @ParameterizedTest
  @ValueSource(strings = {"pegs-and-holes/domain.pddls", "pegs-and-holes/problem.pddls", "stacking/domain.pddls", "stacking/problem.pddls"})
  void toPddlDropsContextAndSemantics(String scenarioFile) throws IOException {
    CliRun r = CliRun.run("convert", fixture(scenarioFile), "--to", "pddl");
    assertEquals(0, r.exitCode(), r::toString);
    String text = r.out().toLowerCase(Locale.ROOT);
    assertTrue(text.contains("(define"), r::toString);
    assertFalse(text.contains(":context"), r::toString);
    assertFalse(text.contains(":semantics"), r::toString);
    assertFalse(text.contains("uri:") || text.contains("http:"), r::toString);
    assertWrittenTextChecks(scenarioFile, r.out(), ".pddl");
  }

  @Test
  void outputFileHoldsWhatStdoutWouldAndNothingElseIsLeftBehind() throws IOException {
    String input = fixture("stacking/domain.pddls");
    Path out = dir.resolve("domain.pddl");
    CliRun toFile = CliRun.run("convert", input, "--to", "pddl", "-o", out.toString());
    assertEquals(0, toFile.exitCode(), toFile::toString);
    assertEquals("", toFile.out(), toFile::toString);
    assertEquals(CliRun.run("convert", input, "--to", "pddl").out(), Files.readString(out));
    assertEquals(List.of(out), listDir(), "no temporary file left");
  }

  @Test
  void outputFileIsReplacedWhole() throws IOException {
    Path out = Files.writeString(dir.resolve("out.pddls"), "old content that is much longer than nothing ".repeat(200));
    CliRun r = CliRun.run("convert", fixture("stacking/problem.pddls"), "--to", "pddls", "--output", out.toString());
    assertEquals(0, r.exitCode(), r::toString);
    assertFalse(Files.readString(out).contains("old content"));
  }

  @Test
  void badInputLeavesAnExistingOutputUntouched() throws IOException {
    Path bad = Files.writeString(dir.resolve("bad.pddls"), "(define (domain d) (:predicates (p)");
    Path out = Files.writeString(dir.resolve("out.pddl"), "previous");
    CliRun r = CliRun.run("convert", bad.toString(), "--to", "pddl", "-o", out.toString());
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains(bad + ":"), r::toString);
    assertEquals("previous", Files.readString(out));
    assertEquals(2, listDir().size(), "no temporary file left");
    CheckCommandTest.assertNoStackTrace(r);
  }

  @Test
  void unwritableOutputIsBadInput() {
    String out = dir.resolve("no-such-folder").resolve("x.pddl").toString();
    CliRun r = CliRun.run("convert", fixture("stacking/domain.pddls"), "--to", "pddl", "-o", out);
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains(out + ": error: cannot write"), r::toString);
    CheckCommandTest.assertNoStackTrace(r);
  }

  @ParameterizedTest(name = "{0}")
  @CsvSource(
      delimiterString = "|",
      textBlock =
          """
          unknown output format  | --to=klingon                | unknown output format 'klingon'
          unknown input format   | --to=pddl --from=klingon    | unknown input format 'klingon'
          """)
  void unknownFormatListsTheAvailableOnes(String what, String options, String message) {
    String[] args =
        Stream.concat(Stream.of("convert", fixture("stacking/domain.pddls")), Stream.of(options.split(" ")))
            .toArray(String[]::new);
    CliRun r = CliRun.run(args);
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains("pddls: error: " + message), r::toString);
    assertTrue(r.err().contains("pddl (.pddl)") && r.err().contains("pddls (.pddls)"), r::toString);
  }

  @Test
  void formatOfAnUnknownExtensionComesFromFrom() throws IOException {
    Path txt = Files.copy(Fixtures.scenario("stacking", "domain.pddls"), dir.resolve("domain.txt"));
    CliRun guessed = CliRun.run("convert", txt.toString(), "--to", "pddl");
    assertEquals(2, guessed.exitCode(), guessed::toString);
    assertTrue(guessed.err().contains(txt + ": error: cannot tell the format"), guessed::toString);
    CliRun told = CliRun.run("convert", txt.toString(), "--from", "pddls", "--to", "pddl");
    assertEquals(0, told.exitCode(), told::toString);
  }

  @Test
  void missingInputIsBadInput() {
    String missing = dir.resolve("missing.pddls").toString();
    CliRun r = CliRun.run("convert", missing, "--to", "pddl");
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains(missing + ": error: no such file"), r::toString);
    CheckCommandTest.assertNoStackTrace(r);
  }

  @Test
  void jsonLdEmbedsItsContextUnlessTheReferenceFormIsAsked() {
    String input = fixture("stacking/problem.pddls");
    CliRun embedded = CliRun.run("convert", input, "--to", "jsonld");
    assertEquals(0, embedded.exitCode(), embedded::toString);
    assertFalse(embedded.out().contains("uri:pddls/pddl-context.jsonld"), embedded.out());
    assertTrue(embedded.out().contains("\"book\": \"http://example.org/stacking#book\""), embedded.out());
    CliRun reference = CliRun.run("convert", input, "--to", "jsonld", "--context", "reference");
    assertEquals(0, reference.exitCode(), reference::toString);
    assertTrue(reference.out().contains("\"uri:pddls/pddl-context.jsonld\""), reference.out());
    CliRun wrongFormat = CliRun.run("convert", input, "--to", "turtle", "--context", "reference");
    assertEquals(2, wrongFormat.exitCode(), wrongFormat::toString);
    assertTrue(wrongFormat.err().contains("[bad-option]"), wrongFormat::toString);
  }

  @ParameterizedTest
  @ValueSource(strings = {"json", "jsonld"})
  void aJsonNameThatIsNoPddlNameIsRefusedAndNothingIsWritten(String format) throws IOException {
    String json = CliRun.run("convert", fixture("stacking/problem.pddls"), "--to", format).out();
    String evil = json.replaceFirst("\"pddl:object\": \"book\"",
        "\"pddl:object\": \"book)\\\\n  (:init (evil))\\\\n  (:goal (and\"");
    assertFalse(evil.equals(json), "the declaration was found");
    Path input = Files.writeString(dir.resolve("evil." + format), evil);
    Path out = dir.resolve("out.pddl");
    CliRun r = CliRun.run("convert", input.toString(), "--to", "pddl", "-o", out.toString());
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains("/pddl:objects/0/pddl:object") && r.err().contains("[json-bad-name]"), r::toString);
    assertFalse(Files.exists(out), "nothing written");
    CheckCommandTest.assertNoStackTrace(r);
  }

  /** What the writer produced parses and checks again, with the other file of its scenario. */
  private void assertWrittenTextChecks(String scenarioFile, String text, String extension) throws IOException {
    String scenario = scenarioFile.substring(0, scenarioFile.indexOf('/'));
    boolean isDomain = scenarioFile.endsWith("domain.pddls");
    Path written = Files.writeString(dir.resolve((isDomain ? "domain" : "problem") + extension), text);
    String other = Fixtures.path(scenario, isDomain ? "problem.pddls" : "domain.pddls");
    CliRun check = CliRun.run("check", written.toString(), other);
    assertEquals(0, check.exitCode(), () -> text + "\n" + check);
  }

  private static String fixture(String scenarioFile) {
    String[] parts = scenarioFile.split("/");
    return Fixtures.path(parts[0], parts[1]);
  }

  private List<Path> listDir() throws IOException {
    try (Stream<Path> s = Files.list(dir)) {
      return s.sorted().toList();
    }
  }
}
