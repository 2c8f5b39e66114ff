package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** {@code pddls validate DOMAIN PROBLEM PLAN}: the verdict, and the first failing step at its line. */
class ValidateCommandTest {

  @TempDir Path dir;
  private Path domain;
  private Path problem;

  @BeforeEach
  void blocks() throws IOException {
    domain = Files.writeString(dir.resolve("d.pddl"), """
        (define (domain hand) (:requirements :strips)
          (:predicates (holding ?x) (free) (on-table ?x))
          (:action pick :parameters (?x) :precondition (and (free) (on-table ?x))
            :effect (and (holding ?x) (not (free)) (not (on-table ?x))))
          (:action drop :parameters (?x) :precondition (holding ?x)
            :effect (and (free) (on-table ?x) (not (holding ?x)))))
        """);
    problem = Files.writeString(dir.resolve("p.pddl"),
        "(define (problem p) (:domain hand) (:objects a b) (:init (free) (on-table a) (on-table b))"
            + " (:goal (holding b)))");
  }

  private CliRun validate(String plan) throws IOException {
    Path file = Files.writeString(dir.resolve("plan"), plan.replace("\\n", "\n"));
    return CliRun.run("validate", domain.toString(), problem.toString(), file.toString());
  }

  @Test
  void aValidPlanSaysSo() throws IOException {
    CliRun r = validate("(pick a)\n(drop a)\n(pick b)\n");
    assertEquals(0, r.exitCode(), r::toString);
    assertEquals("plan valid (3 steps, cost 3)\n", r.out());
  }

  @ParameterizedTest(name = "{0}")
  @CsvSource(delimiter = '|', value = {
    "(pick a)\\n(pick b)         | plan:2:1: error: step 2 (pick b): precondition not satisfied",
    "; comment\\n\\n(pick c)     | plan:3:1: error: step 1 (pick c)",
    "(pick a)\\n(drop a)         | the plan ends without reaching the goal: (holding b) is false",
    "(pick a b)                  | plan:1:1: error: step 1 (pick a b)",
    "(fly a)                     | plan:1:1: error: step 1 (fly a)",
    "pick a                      | plan:1:1: error: expected a step",
  })
  void anInvalidPlanIsReportedAtItsLine(String plan, String message) throws IOException {
    CliRun r = validate(plan.strip());
    assertEquals(ExitCodes.BAD_INPUT, r.exitCode(), r::toString);
    assertTrue(r.err().contains(message), r::toString);
  }

  @Test
  void aMissingPlanIsBadInput() {
    CliRun r = CliRun.run("validate", domain.toString(), problem.toString(), dir.resolve("none").toString());
    assertEquals(ExitCodes.BAD_INPUT, r.exitCode(), r::toString);
    assertTrue(r.err().contains("no such file"), r::toString);
  }

  /** What the parser and the planner take for a name, the validator takes too: one definition of a name. */
  @Test
  void thePlannersOwnPlanOverNamesBeyondAsciiIsValid() throws IOException {
    Path d = Files.writeString(dir.resolve("café.pddl"), """
        (define (domain café) (:requirements :strips)
          (:predicates (servi ?x) (prêt ?x))
          (:action servir :parameters (?x) :precondition (prêt ?x) :effect (servi ?x)))
        """);
    Path p = Files.writeString(dir.resolve("commande.pddl"),
        "(define (problem commande) (:domain café) (:objects crème) (:init (prêt crème)) (:goal (servi crème)))");
    CliRun planned = CliRun.run("plan", "--domain", d.toString(), "--problem", p.toString());
    assertEquals(0, planned.exitCode(), planned::toString);
    Path plan = Files.writeString(dir.resolve("plan.txt"), planned.out());
    CliRun r = CliRun.run("validate", d.toString(), p.toString(), plan.toString());
    assertEquals(0, r.exitCode(), r::toString);
    assertEquals("plan valid (1 step, cost 1)\n", r.out());
  }
}
