package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

class CheckCommandTest {

  /** gcc style with a real position: FILE:LINE:COL: error: MESSAGE. */
  private static final Pattern GCC_ERROR = Pattern.compile("(?m)^(.+):(\\d+):(\\d+): error: .+$");

  private static final String DOMAIN =
      "(define (domain d) (:requirements :strips :typing) (:types t)"
          + " (:predicates (p ?x - t))"
          + " (:action a :parameters (?x - t) :precondition (p ?x) :effect (not (p ?x))))";

  @TempDir Path dir;

  @ParameterizedTest
  @ValueSource(strings = {"pegs-and-holes", "stacking"})
  void sharedScenariosCheckInEitherOrder(String scenario) {
    String domain = Fixtures.path(scenario, "domain.pddls");
    String problem = Fixtures.path(scenario, "problem.pddls");
    for (CliRun r : new CliRun[] {CliRun.run("check", domain, problem), CliRun.run("check", problem, domain)}) {
      assertEquals(0, r.exitCode(), r::toString);
      assertFalse(r.err().contains("error:"), r::toString);
    }
  }

  @ParameterizedTest(name = "{0}")
  @CsvSource(
      delimiterString = "|",
      textBlock =
          """
          unclosed define        | (define (domain d) (:requirements :strips)
          stray token            | (define (domain d) (:requirements :strips) banana)
          undeclared predicate   | (define (domain d) (:requirements :strips) (:predicates (p)) (:action a :parameters () :precondition (q) :effect (p)))
          wrong arity            | (define (domain d) (:requirements :strips) (:predicates (p ?x)) (:action a :parameters (?y) :precondition (p ?y ?y) :effect (p ?y)))
          undeclared variable    | (define (domain d) (:requirements :strips) (:predicates (p ?x)) (:action a :parameters () :precondition (p ?z) :effect (p ?z)))
          undeclared type        | (define (domain d) (:requirements :strips :typing) (:predicates (p ?x - nothing)))
          undefined prefix       | (define (domain d) (:requirements :strips :semantics) (:context p - kk:available) (:predicates (p)))
          conflicting term       | (define (domain d) (:requirements :strips :semantics) (:context p - uri:a p - uri:b) (:predicates (p)))
          unloadable reference   | (define (domain d) (:requirements :strips :semantics) (:context <https://example.org/ctx.jsonld>) (:predicates (p)))
          """)
  void badDomainFailsWithGccStyleError(String what, String text) throws IOException {
    Path file = write("bad.pddl", text);
    CliRun r = CliRun.run("check", file.toString());
    assertEquals(2, r.exitCode(), r::toString);
    var m = GCC_ERROR.matcher(r.err());
    assertTrue(m.find(), () -> "no FILE:LINE:COL: error: line for " + what + "\n" + r);
    assertEquals(file.toString(), m.group(1), r::toString);
    assertNoStackTrace(r);
  }

  @Test
  void reportsTheErrorsOfEveryFileInOneRun() throws IOException {
    Path syntax = write("syntax.pddl", "(define (domain d) (:requirements :strips)");
    Path semantic =
        write("semantic.pddl", "(define (domain e) (:requirements :strips) (:predicates (p))"
            + " (:action a :parameters () :precondition (q) :effect (r)))");
    Path good = write("good.pddl", DOMAIN);
    CliRun r = CliRun.run("check", syntax.toString(), good.toString(), semantic.toString());
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains(syntax + ":"), r::toString);
    long semanticErrors = r.err().lines().filter(l -> l.startsWith(semantic + ":") && l.contains(" error: ")).count();
    assertTrue(semanticErrors >= 2, () -> "both undeclared predicates (q, r) reported\n" + r);
    assertFalse(r.err().contains(good + ":"), r::toString);
  }

  @Test
  void problemIsCheckedAgainstTheDomainItNames() throws IOException {
    Path domain = write("domain.pddl", DOMAIN);
    Path problem = write("problem.pddl", "(define (problem p1) (:domain d) (:objects o - t) (:init (p o)) (:goal (q o)))");
    CliRun r = CliRun.run("check", problem.toString(), domain.toString());
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(GCC_ERROR.matcher(r.err()).find(), r::toString);
    assertTrue(r.err().contains(problem + ":"), r::toString);
  }

  @Test
  void problemWithoutItsDomainIsCheckedAloneWithAWarning() {
    CliRun r = CliRun.run("check", Fixtures.path("stacking", "problem.pddls"));
    assertEquals(0, r.exitCode(), r::toString);
    assertTrue(r.err().contains("warning:"), r::toString);
    assertTrue(r.err().contains("domain-dependent checks skipped"), r::toString);
  }

  @Test
  void strictRejectsWhatLenientOnlyWarnsAbout() throws IOException {
    // = without :equality: accepted by default (published benchmarks do it), an error with --strict.
    Path file = write("quirk.pddl",
        "(define (domain d) (:requirements :strips) (:predicates (p ?x))"
            + " (:action a :parameters (?x ?y) :precondition (and (p ?x) (not (= ?x ?y))) :effect (p ?y)))");
    CliRun lenient = CliRun.run("check", file.toString());
    assertEquals(0, lenient.exitCode(), lenient::toString);
    assertTrue(lenient.err().contains("warning:"), lenient::toString);
    CliRun strict = CliRun.run("check", "--strict", file.toString());
    assertEquals(2, strict.exitCode(), strict::toString);
    assertTrue(GCC_ERROR.matcher(strict.err()).find(), strict::toString);
  }

  @Test
  void missingFileIsBadInputNotACrash() throws IOException {
    Path good = write("good.pddl", DOMAIN);
    String missing = dir.resolve("nope.pddl").toString();
    CliRun r = CliRun.run("check", missing, good.toString());
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains(missing + ": error: no such file"), r::toString);
    assertNoStackTrace(r);
  }

  @Test
  void garbageIsBadInputNotACrash() throws IOException {
    Path file = dir.resolve("garbage.pddl");
    Files.write(file, new byte[] {(byte) 0xff, (byte) 0xfe, 0, 1, 2, '(', '(', (byte) 0xc3});
    CliRun r = CliRun.run("check", file.toString());
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains(file + ":"), r::toString);
    assertNoStackTrace(r);
  }

  static void assertNoStackTrace(CliRun r) {
    assertFalse(r.err().contains("\tat "), r::toString);
    assertFalse(r.err().contains("internal error"), r::toString);
  }

  private Path write(String name, String text) throws IOException {
    return Files.writeString(dir.resolve(name), text);
  }
}
