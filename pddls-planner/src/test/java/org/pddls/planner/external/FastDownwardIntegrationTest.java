package org.pddls.planner.external;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.pddls.core.plan.Plan;
import org.pddls.core.testing.CorpusManifest;
import org.pddls.planner.PlanningException;
import org.pddls.planner.PlanningResult.NoPlanReason;
import org.pddls.planner.PlanningResult;

/** The real Fast Downward (pip install up-fast-downward, or PDDLS_FAST_DOWNWARD); skipped when absent. */
class FastDownwardIntegrationTest {

  private static FastDownwardPlanner installed;

  @TempDir Path temporary;

  @BeforeAll
  static void locate() {
    installed = FastDownwardPlanner.builder().timeout(Duration.ofSeconds(60)).build();
  }

  private FastDownwardPlanner.Builder planner() {
    assumeTrue(installed.locate().isPresent(),
        "Fast Downward is not installed: pip install up-fast-downward, or set PDDLS_FAST_DOWNWARD");
    return installed.toBuilder().temporaryDirectory(temporary);
  }

  @AfterEach
  void leavesNothingBehind() throws IOException {
    assertEquals(List.of(), Scripts.contents(temporary), "the temporary directory must be deleted");
    assertEquals(List.of(), Scripts.leftoverProcesses(), "no planner process may survive its call");
  }

  static Stream<CorpusManifest.Pair> corpusProblems() {
    CorpusManifest corpus = CorpusManifest.require();
    return Stream.of(
        "ipc-2000--blocks-strips-typed/instance-6.pddl",
        "ipc-1998--gripper-round-1-strips/instance-1.pddl",
        "ipc-2000--logistics-strips-typed/instance-1.pddl").map(corpus::pair);
  }

  @ParameterizedTest(name = "{0}")
  @MethodSource("corpusProblems")
  void lamaFirstSolvesCorpusProblems(CorpusManifest.Pair entry) {
    PlanningResult result = planner().build().plan(Tasks.domain(entry.domain()), Tasks.problem(entry.problem()));
    Plan plan = assertInstanceOf(PlanningResult.Solved.class, result, () -> result.toString()).plan();
    assertFalse(plan.steps().isEmpty(), "a non-trivial problem needs steps");
    assertEquals(plan.length(), plan.cost().orElseThrow(), 0.0, "unit cost: cost = length");
  }

  @Test
  void optimalSearchFindsTheOneStepPlan() {
    PlanningResult result = planner().optimal(true).build().plan(Tasks.domain(), Tasks.solvable());
    Plan plan = assertInstanceOf(PlanningResult.Solved.class, result).plan();
    assertEquals("(Drive Home Work)", plan.steps().get(0).toString());
    assertEquals(1, plan.length());
  }

  @Test
  void aRelaxedUnreachableGoalIsUnsolvable() {
    PlanningResult result = planner().build().plan(Tasks.domain(), Tasks.relaxedUnsolvable());
    assertEquals(NoPlanReason.UNSOLVABLE, assertInstanceOf(PlanningResult.NoPlan.class, result).reason());
  }

  @Test
  void anExhaustedSearchIsUnsolvable() {
    PlanningResult result = planner().build().plan(Tasks.domain(), Tasks.searchUnsolvable());
    assertEquals(NoPlanReason.UNSOLVABLE, assertInstanceOf(PlanningResult.NoPlan.class, result).reason());
  }

  @Test
  void aTinyTimeoutIsATimeLimitAndKillsEverything() {
    CorpusManifest.Pair hard = CorpusManifest.require().pair("agricola-sat18-strips/p11.pddl");
    long start = System.nanoTime();
    PlanningResult result = planner().timeout(Duration.ofMillis(700)).build()
        .plan(Tasks.domain(hard.domain()), Tasks.problem(hard.problem()));
    Duration took = Duration.ofNanos(System.nanoTime() - start);
    assertEquals(NoPlanReason.TIME_LIMIT, assertInstanceOf(PlanningResult.NoPlan.class, result).reason());
    assertTrue(took.compareTo(Duration.ofSeconds(10)) < 0, "returned after " + took);
  }

  @Test
  void aDriverErrorCarriesItsMessage() {
    FastDownwardPlanner planner = planner().extraArguments(List.of("--no-such-option")).build();
    PlanningException error = assertThrows(PlanningException.class,
        () -> planner.plan(Tasks.domain(), Tasks.solvable()));
    assertTrue(error.getMessage().contains("--no-such-option"), error.getMessage());
  }
}
