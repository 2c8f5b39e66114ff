package org.pddls.planner.external;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.OptionalDouble;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.condition.DisabledOnOs;
import org.junit.jupiter.api.condition.OS;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanStep;
import org.pddls.planner.PlanningException;
import org.pddls.planner.PlanningResult;
import org.pddls.planner.UnsupportedFeatureException;

/**
 * Fast Downward's exit codes (driver/returncodes.py), played by a fake driver: a script that writes
 * {@code sas_plan} as FD does (lower-cased) and exits with the code under test.
 */
@DisabledOnOs(OS.WINDOWS)
class FastDownwardExitCodeTest {

  @TempDir Path scripts;
  @TempDir Path temporary;

  private PlanningResult runFake(String body) throws IOException {
    Path driver = Scripts.write(scripts, "fake-fast-downward", body);
    FastDownwardPlanner planner = FastDownwardPlanner.builder().executable(driver)
        .temporaryDirectory(temporary).build();
    try {
      return planner.plan(Tasks.domain(), Tasks.solvable());
    } finally {
      assertEquals(List.of(), Scripts.contents(temporary), "the temporary directory must be deleted");
    }
  }

  /** Each case: exit code, whether the fake writes a plan, what the adapter answers. */
  @ParameterizedTest(name = "exit {0}, plan written: {1} -> {2}")
  @CsvSource({
      "0,  true,  SOLVED",
      "1,  true,  SOLVED",
      "2,  true,  SOLVED",
      "3,  true,  SOLVED",
      "10, false, UNSOLVABLE",
      "11, false, UNSOLVABLE",
      "12, false, INCOMPLETE",
      "13, false, INCOMPLETE",
      "20, false, MEMORY_LIMIT",
      "21, false, TIME_LIMIT",
      "22, false, MEMORY_LIMIT",
      "23, false, TIME_LIMIT",
      "24, false, MEMORY_LIMIT",
      "0,  false, ERROR",
      "30, false, ERROR",
      "31, false, ERROR",
      "32, false, ERROR",
      "33, false, ERROR",
      "34, false, ERROR",
      "35, false, ERROR",
      "36, false, ERROR",
      "37, false, ERROR",
      "99, false, ERROR",
      "137, false, ERROR",
  })
  void mapsExitCodes(int code, boolean writesPlan, String expected) throws IOException {
    String body = (writesPlan ? "printf '(drive home work)\\n; cost = 1 (unit cost)\\n' > sas_plan\n" : "")
        + "echo 'translator says: something went wrong' >&2\nexit " + code;
    if (expected.equals("ERROR")) {
      PlanningException error = assertThrows(PlanningException.class, () -> runFake(body));
      assertTrue(error.getMessage().contains("code " + code), error.getMessage());
      assertTrue(error.getMessage().contains("something went wrong"), "carries the output: " + error.getMessage());
      return;
    }
    PlanningResult result = runFake(body);
    if (expected.equals("SOLVED")) {
      Plan plan = assertInstanceOf(PlanningResult.Solved.class, result).plan();
      assertEquals(List.of(PlanStep.of("Drive", "Home", "Work")), plan.steps());
      assertEquals("(Drive Home Work)", plan.steps().get(0).toString(), "names spelled as in the domain");
      assertEquals(OptionalDouble.of(1), plan.cost());
    } else {
      assertEquals(expected, assertInstanceOf(PlanningResult.NoPlan.class, result).reason().name());
    }
  }

  /** Exit 34: the search names what it cannot do; the adapter says it as the PDDL requirement. */
  @ParameterizedTest(name = "{0} -> {1}")
  @CsvSource(delimiter = '|', value = {
      "This configuration does not support axioms! | :derived-predicates",
      "Translator axioms: 0\\nThis configuration does not support conditional effects (operator 3)! | :conditional-effects",
      "Unsupported | a feature of this task",
  })
  void anUnsupportedFeatureIsNamed(String printed, String feature) {
    // printf turns the two characters \n into a line break: the translator's lines come above the search's.
    UnsupportedFeatureException e = assertThrows(UnsupportedFeatureException.class,
        () -> runFake("printf '" + printed + "\\n'\nexit 34"));
    assertEquals(feature, e.feature());
    String[] lines = printed.split("\\\\n");
    assertTrue(e.getMessage().contains(lines[lines.length - 1]), e.getMessage());
  }

  @Test
  void takesTheLastPlanOfAnAnytimeSeries() throws IOException {
    String body = "for i in 1 2 10; do printf \"(drive home work)\\n; cost = $i\\n\" > sas_plan.$i; done\nexit 0";
    Plan plan = assertInstanceOf(PlanningResult.Solved.class, runFake(body)).plan();
    assertEquals(OptionalDouble.of(10), plan.cost());
  }

  /** Each case: what the anytime search wrote before it was killed at the time limit, and the answer. */
  @ParameterizedTest(name = "{0} -> {1}")
  @CsvSource(delimiter = '#', value = {
      "(drive home work)\\n; cost = 1\\n  # SOLVED",
      "(drive home work)\\n               # TIME_LIMIT",
  })
  void aTimeoutKeepsOnlyACompletelyWrittenPlan(String planText, String expected) throws IOException {
    Path driver = Scripts.write(scripts, "fake-fast-downward", "printf '" + planText.strip() + "' > sas_plan.1\nsleep 30");
    PlanningResult result = FastDownwardPlanner.builder().executable(driver).timeout(Duration.ofMillis(500))
        .temporaryDirectory(temporary).build().plan(Tasks.domain(), Tasks.solvable());
    assertEquals(expected, result instanceof PlanningResult.NoPlan noPlan ? noPlan.reason().name() : "SOLVED");
    assertEquals(List.of(), Scripts.contents(temporary), "the temporary directory must be deleted");
    assertEquals(List.of(), Scripts.leftoverProcesses(), "the fake driver must be killed");
  }

  @Test
  void passesTheAliasAndTheTaskFiles() throws IOException {
    String body = "echo \"$@\" > args.txt\n"
        + "case \"$*\" in *'--alias seq-opt-lmcut '*domain.pddl*problem.pddl) "
        + "printf '(drive home work)\\n; cost = 1\\n' > sas_plan; exit 0;; esac\nexit 36";
    assertInstanceOf(PlanningResult.Solved.class, runFakeOptimal(body));
  }

  private PlanningResult runFakeOptimal(String body) throws IOException {
    Path driver = Scripts.write(scripts, "fake-fast-downward", body);
    return FastDownwardPlanner.builder().executable(driver).optimal(true).temporaryDirectory(temporary).build()
        .plan(Tasks.domain(), Tasks.solvable());
  }

  @Test
  void anUnreadablePlanIsAnError() throws IOException {
    PlanningException error = assertThrows(PlanningException.class,
        () -> runFake("echo 'this is no plan' > sas_plan\nexit 0"));
    assertTrue(error.getMessage().contains("cannot be read"), error.getMessage());
  }

  @Test
  void aMissingExplicitDriverSaysSo() {
    FastDownwardPlanner planner = FastDownwardPlanner.builder().executable(scripts.resolve("nowhere.py")).build();
    PlanningException error = assertThrows(PlanningException.class,
        () -> planner.plan(Tasks.domain(), Tasks.solvable()));
    assertTrue(error.getMessage().contains("nowhere.py"), error.getMessage());
  }

  @Test
  void aMissingPythonSaysHowToInstall() {
    FastDownwardPlanner planner = FastDownwardPlanner.builder().python(scripts.resolve("no-python")).build();
    org.junit.jupiter.api.Assumptions.assumeTrue(System.getenv(FastDownwardPlanner.PATH_VARIABLE) == null,
        "PDDLS_FAST_DOWNWARD is set, so Python is not asked");
    PlanningException error = assertThrows(PlanningException.class,
        () -> planner.plan(Tasks.domain(), Tasks.solvable()));
    assertTrue(error.getMessage().contains("pip install up-fast-downward"), error.getMessage());
    assertTrue(error.getMessage().contains("--planner-path"), error.getMessage());
  }
}
