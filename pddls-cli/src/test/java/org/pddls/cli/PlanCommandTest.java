package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.StringReader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.ModelFactory;
import org.apache.jena.rdf.model.ResourceFactory;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** {@code pddls plan}: resolve and plan in one command, plans with IRIs, exit 3 with the reason when none. */
class PlanCommandTest {

  @TempDir Path dir;

  private static CliRun plan(String example, String... more) {
    List<String> args = new ArrayList<>(List.of("plan"));
    args.addAll(Fixtures.example(example));
    args.addAll(List.of(more));
    return CliRun.run(args.toArray(String[]::new));
  }

  private Path write(String name, String text) throws IOException {
    return Files.writeString(dir.resolve(name), text);
  }

  private static final String DOMAIN = """
      (define (domain lamp) (:requirements :strips :negative-preconditions)
        (:predicates (on) (broken))
        (:action switch-on :parameters () :precondition (and (not (on)) (not (broken))) :effect (on)))
      """;

  @Test
  void thePaperExampleIsPlannedWithTheInferredFact() {
    CliRun r = plan("pegs-and-holes");
    assertEquals(0, r.exitCode(), r::toString);
    assertEquals("(pick-n-insert CylindricalPillar_1 CylindricalHole_4)\n; cost = 1\n", r.out());
    assertTrue(r.err().contains("pddls plan: 1 step, cost 1, by embedded"), r::toString);
  }

  @Test
  void jsonLdNamesTheSkillAndObjectsByIri() {
    CliRun r = plan("pegs-and-holes", "--format", "jsonld", "--quiet");
    assertEquals(0, r.exitCode(), r::toString);
    Model model = ModelFactory.createDefaultModel().read(new StringReader(r.out()), null, "JSON-LD");
    assertTrue(model.contains(null, ResourceFactory.createProperty("uri:pddls#action"),
        model.createResource("uri:cril/action/pick-n-insert")), r.out());
    assertTrue(model.contains(null, ResourceFactory.createProperty("uri:pddls#objectIri"),
        model.createResource("uri:cril/demo2/CylindricalHole_4")), r.out());
    assertEquals("", r.err());
  }

  @Test
  void jsonNamesBothVendorsSkillsByTheirOwnIrisAfterTheMerge() {
    CliRun r = plan("two-vendors", "--format", "json", "--quiet");
    assertEquals(0, r.exitCode(), r::toString);
    assertTrue(r.out().contains("\"actionIri\": \"http://vendor-a.example/skills#movePart\"")
        && r.out().contains("\"actionIri\": \"http://vendor-b.example/vocab#inspect\""), r.out());
    assertTrue(r.out().contains("\"iri\": \"http://example.org/cell#cameraStation\""), r.out());
  }

  /**
   * Every resolved example is planned by the embedded planner and, where it is installed, by Fast
   * Downward, whose translator and search so accept the resolver's plain PDDL.
   */
  @ParameterizedTest(name = "{0} by {1}")
  @CsvSource({
    "pegs-and-holes, embedded", "stacking, embedded", "two-vendors, embedded",
    "pegs-and-holes, fast-downward", "stacking, fast-downward", "two-vendors, fast-downward",
  })
  void everyExampleIsPlannedFromItsResolvedPddl(String example, String planner) {
    CliRun r = plan(example, "--planner", planner, "--quiet");
    if (planner.equals("fast-downward")) {
      Assumptions.assumeFalse(r.err().contains("pip install up-fast-downward"), "Fast Downward is not installed");
    }
    assertEquals(0, r.exitCode(), r::toString);
    assertTrue(r.out().startsWith("(") && r.out().contains("; cost = "), r::toString);
  }

  @Test
  void theSeedsDemo2IsUnsolvableAndSaysWhichPillarIsStuck() {
    Assumptions.assumeTrue(Files.isDirectory(Fixtures.PEER), "IBM's demo2 not found at " + Fixtures.PEER);
    CliRun r = plan("demo2");
    assertEquals(ExitCodes.NO_PLAN, r.exitCode(), r::toString);
    assertTrue(r.err().contains("no reachable action involves SquarePillar_3"), r::toString);
    assertEquals("", r.out());
  }

  @ParameterizedTest(name = "--search {0}")
  @CsvSource({"greedy", "lama", "wastar", "astar"})
  void everyEmbeddedSearchPlansThePaperExample(String search) {
    CliRun r = plan("pegs-and-holes", "--search", search, "--quiet");
    assertEquals(0, r.exitCode(), r::toString);
    assertEquals("(pick-n-insert CylindricalPillar_1 CylindricalHole_4)\n; cost = 1\n", r.out());
  }

  @Test
  void anytimePrintsEachBetterPlanThenTheAnswer() {
    CliRun r = plan("pegs-and-holes", "--anytime", "--timeout", "20", "--quiet");
    assertEquals(0, r.exitCode(), r::toString);
    assertEquals("; plan 1: 1 step, cost 1\n(pick-n-insert CylindricalPillar_1 CylindricalHole_4)\n; cost = 1\n"
        + "(pick-n-insert CylindricalPillar_1 CylindricalHole_4)\n; cost = 1\n", r.out());
  }

  @Test
  void anytimeIsRefusedWithOptimalPlans() {
    CliRun r = plan("pegs-and-holes", "--anytime", "--optimal");
    assertEquals(ExitCodes.BAD_INPUT, r.exitCode(), r::toString);
    assertTrue(r.err().contains("--anytime"), r::toString);
  }

  @Test
  void plainPddlIsPlannedAndThePlanValidates() throws IOException {
    Path domain = write("lamp.pddl", DOMAIN);
    Path problem = write("p.pddl", "(define (problem p) (:domain lamp) (:init) (:goal (on)))");
    Path out = dir.resolve("plan.txt");
    CliRun r = CliRun.run("plan", "--domain", domain.toString(), "--problem", problem.toString(),
        "--out", out.toString(), "--optimal");
    assertEquals(0, r.exitCode(), r::toString);
    assertEquals("(switch-on)\n; cost = 1\n", Files.readString(out));
    CliRun v = CliRun.run("validate", domain.toString(), problem.toString(), out.toString());
    assertEquals(0, v.exitCode(), v::toString);
  }

  @Test
  void anUnreachableGoalIsNamed() throws IOException {
    Path domain = write("lamp.pddl", DOMAIN);
    Path problem = write("p.pddl", "(define (problem p) (:domain lamp) (:init (broken)) (:goal (on)))");
    CliRun r = CliRun.run("plan", "--domain", domain.toString(), "--problem", problem.toString());
    assertEquals(ExitCodes.NO_PLAN, r.exitCode(), r::toString);
    assertTrue(r.err().contains("unreachable goal: (on)"), r::toString);
  }

  @Test
  void aCommandTemplateRunsAnyPlanner() throws IOException {
    Path domain = write("lamp.pddl", DOMAIN);
    Path problem = write("p.pddl", "(define (problem p) (:domain lamp) (:init) (:goal (on)))");
    Path script = write("fake-planner.sh", "#!/bin/sh\necho '(switch-on)' > \"$3\"\n");
    script.toFile().setExecutable(true);
    CliRun r = CliRun.run("plan", "--domain", domain.toString(), "--problem", problem.toString(),
        "--planner", "command", "--planner-command", script + " {domain} {problem} {plan}", "--format", "json");
    assertEquals(0, r.exitCode(), r::toString);
    assertTrue(r.out().contains("\"planner\": \"command\"") && r.out().contains("\"action\": \"switch-on\""),
        r::toString);
  }

  @Test
  void badInputLeavesNoPlanFile() throws IOException {
    Path out = dir.resolve("plan.txt");
    CliRun r = CliRun.run("plan", "--domain", write("d.pddl", "(define (domain d)").toString(),
        "--problem", write("p.pddl", "(define (problem p) (:domain d) (:goal (and)))").toString(),
        "--out", out.toString());
    assertEquals(ExitCodes.BAD_INPUT, r.exitCode(), r::toString);
    assertFalse(Files.exists(out));
    assertTrue(r.err().contains("d.pddl:1:"), r::toString);
  }

  @ParameterizedTest(name = "{0} -> {1}")
  @CsvSource(delimiter = '|', value = {
    "--format yaml                          | unknown format 'yaml'",
    "--planner magic                        | unknown planner 'magic'",
    "--planner command                      | --planner command needs --planner-command",
    "--planner-command x                    | --planner-command needs --planner command",
    "--timeout 0                            | the timeout must be a positive number",
    "--planner-path /nowhere                | the embedded planner has no path",
    "--search best                          | unknown search 'best'",
    "--search greedy --optimal              | --optimal is --search astar",
    "--search wastar --weight 0.5           | the weight must be at least 1",
    "--planner enhsp --search astar         | --search is an option of the embedded planner",
    "--max-memory lots                      | cannot read --max-memory 'lots'",
    "--max-memory 150%                      | cannot read --max-memory '150%'",
  })
  void badOptionsAreBadInput(String options, String message) {
    CliRun r = plan("pegs-and-holes", options.trim().split(" "));
    assertEquals(ExitCodes.BAD_INPUT, r.exitCode(), r::toString);
    assertTrue(r.err().contains(message), r::toString);
  }

  @Test
  void derivedPredicatesArePlanned() throws IOException {
    Path domain = write("d.pddl", """
        (define (domain d) (:requirements :strips :derived-predicates)
          (:predicates (p) (q))
          (:derived (q) (p))
          (:action a :parameters () :precondition (and) :effect (p)))
        """);
    Path problem = write("p.pddl", "(define (problem p) (:domain d) (:init) (:goal (q)))");
    CliRun r = CliRun.run("plan", "--domain", domain.toString(), "--problem", problem.toString());
    assertEquals(ExitCodes.OK, r.exitCode(), r::toString);
    assertTrue(r.out().startsWith("(a)\n"), r::toString);
  }

  @Test
  void derivedPredicatesThatAreNotStratifiedAreBadInputAtTheRule() throws IOException {
    Path domain = write("d.pddl", """
        (define (domain d) (:requirements :strips :derived-predicates :negative-preconditions)
          (:predicates (p) (q))
          (:derived (p) (not (q)))
          (:derived (q) (not (p)))
          (:action a :parameters () :precondition (p) :effect (q)))
        """);
    Path problem = write("p.pddl", "(define (problem p) (:domain d) (:init) (:goal (q)))");
    CliRun r = CliRun.run("plan", "--domain", domain.toString(), "--problem", problem.toString());
    assertEquals(ExitCodes.BAD_INPUT, r.exitCode(), r::toString);
    assertTrue(r.err().contains("d.pddl:") && r.err().contains("[not-stratified]"), r::toString);
  }

  @Test
  void aCommandPlannersInvalidPlanIsAnErrorNamingThePlannerAndTheStep() throws IOException {
    Path domain = write("lamp.pddl", DOMAIN);
    Path problem = write("p.pddl", "(define (problem p) (:domain lamp) (:init) (:goal (on)))");
    Path script = write("fake-planner.sh", "#!/bin/sh\necho '(switch-on)'\necho '(switch-off)'\n");
    script.toFile().setExecutable(true);
    CliRun r = CliRun.run("plan", "--domain", domain.toString(), "--problem", problem.toString(),
        "--planner", "command", "--planner-command", script + " {domain} {problem}", "--format", "jsonld");
    assertEquals(ExitCodes.INTERNAL_ERROR, r.exitCode(), r::toString);
    assertEquals("", r.out(), "an invalid plan is never printed");
    assertTrue(r.err().contains("planner 'command'") && r.err().contains("step 2 (switch-off): unknown action"),
        r::toString);
  }

  @Test
  void aCommandPlannersHugeOutputIsCappedNotReadAsAPlan() throws IOException {
    Path domain = write("lamp.pddl", DOMAIN);
    Path problem = write("p.pddl", "(define (problem p) (:domain lamp) (:init) (:goal (on)))");
    Path script = write("fake-planner.sh", "#!/bin/sh\nyes '(switch-on)' | head -c 50000000\n");
    script.toFile().setExecutable(true);
    CliRun r = CliRun.run("plan", "--domain", domain.toString(), "--problem", problem.toString(),
        "--planner", "command", "--planner-command", script + " {domain} {problem}", "--timeout", "30");
    assertEquals(ExitCodes.INTERNAL_ERROR, r.exitCode(), r::toString);
    assertEquals("", r.out());
    assertTrue(r.err().contains("wrote more than 16 MiB of plan output"), r::toString);
  }

  /**
   * Grounding 400 things takes far longer than 10 ms on any machine, and the planner gets what is left of the
   * command's deadline (at least a millisecond): the deadline stops the grounding, not only a search.
   */
  @Test
  void theTimeoutCoversGroundingALargeTask(@TempDir Path dir) throws IOException {
    // 400 things on the table: 160,000 put actions to ground, in fewer tokens, objects and init elements than
    // the parser and checker count before they look at the clock, so grounding is the first stage to see
    // that the 10 ms have passed, on any machine.
    StringBuilder problem = new StringBuilder("(define (problem stacking-400) (:domain stacking) (:objects");
    StringBuilder init = new StringBuilder();
    for (int i = 0; i < 400; i++) {
      problem.append(" t").append(i);
      init.append(" (on-table t").append(i).append(") (clear t").append(i).append(')');
    }
    problem.append(" - thing) (:init").append(init).append(") (:goal (on t0 t1)))");
    Path file = Files.writeString(dir.resolve("problem.pddl"), problem);
    Path folder = Fixtures.root().resolve("planning").resolve("stacking-300");
    CliRun r = CliRun.run("plan", "--domain", folder.resolve("domain.pddl").toString(),
        "--problem", file.toString(), "--timeout", "0.01");
    assertEquals(ExitCodes.NO_PLAN, r.exitCode(), r::toString);
    assertTrue(r.err().contains("time limit") && r.err().contains("while grounding"), r::toString);
    assertTrue(r.err().contains("(the command's --timeout of 0.01 s has passed)"), r::toString);
  }
}
