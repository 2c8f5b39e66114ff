package org.pddls.planner.external;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanStep;
import org.pddls.core.testing.CorpusManifest;
import org.pddls.planner.PlanningResult.NoPlanReason;
import org.pddls.planner.PlanningResult;

/**
 * The real ENHSP (pip install up-enhsp, or PDDLS_ENHSP) on IBM's numeric demo2, parsed as PDDLS
 * (its {@code :context} is dropped when written as plain PDDL); skipped when absent.
 */
class EnhspIntegrationTest {

  /** IBM's inputs sit beside the corpus: {@code ../shared/peer/ibm-pddls-demo2}. */
  private static final Path DEMO2 = Path.of(System.getProperty("pddls.corpus", "../shared/corpus"))
      .resolveSibling("peer").resolve("ibm-pddls-demo2");
  private static EnhspPlanner installed;

  @TempDir Path temporary;

  @BeforeAll
  static void locate() {
    installed = EnhspPlanner.builder().timeout(Duration.ofSeconds(60)).build();
  }

  private EnhspPlanner planner() {
    assumeTrue(installed.locate().isPresent(), "ENHSP is not installed: pip install up-enhsp, or set PDDLS_ENHSP");
    return installed.toBuilder().temporaryDirectory(temporary).build();
  }

  private static Domain demo2Domain() {
    assumeTrue(Files.isRegularFile(DEMO2.resolve("demo2_domain.pddls")), "IBM's demo2 is not at " + DEMO2);
    return Tasks.domain(DEMO2.resolve("demo2_domain.pddls"));
  }

  @AfterEach
  void leavesNothingBehind() throws IOException {
    assertEquals(List.of(), Scripts.contents(temporary), "the temporary directory must be deleted");
    assertEquals(List.of(), Scripts.leftoverProcesses(), "no planner process may survive its call");
  }

  @Test
  void demo2WithItsOwnDataIsUnsolvable() {
    Domain domain = demo2Domain();
    Problem problem = Tasks.problem(DEMO2.resolve("demo2_problem.pddls"));
    PlanningResult result = planner().plan(domain, problem);
    assertEquals(NoPlanReason.UNSOLVABLE, assertInstanceOf(PlanningResult.NoPlan.class, result).reason());
  }

  @Test
  void demo2WithTheResolvedFactsIsSolvedInThreeSteps() throws IOException {
    Domain domain = demo2Domain();
    // What the resolver would add: the problem's commented-out insertable facts.
    String text = Files.readString(DEMO2.resolve("demo2_problem.pddls")).replace("; (insertable", "(insertable");
    Problem problem = Tasks.PARSER.parseProblem(text, "demo2_problem_resolved.pddls", ErrorHandler.silent());
    PlanningResult result = planner().plan(domain, problem);
    Plan plan = assertInstanceOf(PlanningResult.Solved.class, result, result::toString).plan();
    assertEquals(3, plan.length());
    assertTrue(plan.steps().contains(PlanStep.of("pick-n-insert", "SquarePillar_3", "SquareHole_6")), plan.toString());
    assertEquals(3.0, plan.cost().orElseThrow(), 0.0);
  }

  @Test
  void solvesANumericCorpusProblemWhoseNamesDifferInCase() {
    // depots types its objects Depot and declares depot: ENHSP alone rejects it ("Depot not found").
    CorpusManifest.Pair depots = CorpusManifest.require().pair("ipc-2002--depots-numeric-automatic/instance-1.pddl");
    PlanningResult result = planner().plan(Tasks.domain(depots.domain()), Tasks.problem(depots.problem()));
    Plan plan = assertInstanceOf(PlanningResult.Solved.class, result, result::toString).plan();
    assertTrue(plan.length() > 0);
  }

  @Test
  void aTinyTimeoutIsATimeLimit() {
    PlanningResult result = planner().toBuilder().timeout(Duration.ofMillis(100)).build()
        .plan(Tasks.domain(), Tasks.solvable());
    assertEquals(NoPlanReason.TIME_LIMIT, assertInstanceOf(PlanningResult.NoPlan.class, result).reason());
  }

  @Test
  void aClassicalProblemIsSolvedToo() {
    PlanningResult result = planner().plan(Tasks.domain(), Tasks.solvable());
    Plan plan = assertInstanceOf(PlanningResult.Solved.class, result, result::toString).plan();
    assertEquals(List.of(PlanStep.of("Drive", "Home", "Work")), plan.steps());
  }
}
