package org.pddls.planner.external;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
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

/**
 * ENHSP's outputs (it exits with 0 whatever happens), as ENHSP 0.1.1 of up-enhsp prints them, played by
 * a fake {@code java} that prints the output under test and writes the {@code -sp} plan file.
 */
@DisabledOnOs(OS.WINDOWS)
class EnhspOutputTest {

  @TempDir Path scripts;
  @TempDir Path temporary;

  private PlanningResult runFake(String stdout, String stderr, int code, List<String> search) throws IOException {
    Path jar = Files.writeString(scripts.resolve("enhsp.jar"), "not a jar");
    String body = "while [ $# -gt 0 ]; do if [ \"$1\" = -sp ]; then plan=\"$2\"; fi; shift; done\n"
        + "case '" + stdout + "' in *'Problem Solved'*) printf '(drive home work)\\n' > \"$plan\";; esac\n"
        + "printf '" + stdout + "\\n'\nprintf '" + stderr + "\\n' >&2\nexit " + code;
    Path java = Scripts.write(scripts, "fake-java", body);
    EnhspPlanner planner = EnhspPlanner.builder().jar(jar).java(java).search(search)
        .temporaryDirectory(temporary).build();
    try {
      return planner.plan(Tasks.domain(), Tasks.solvable());
    } finally {
      assertEquals(List.of(), Scripts.contents(temporary), "the temporary directory must be deleted");
    }
  }

  /** Each case: stdout, stderr, exit code, what the adapter answers. */
  @ParameterizedTest(name = "{3}: {0} / {1}")
  @CsvSource(delimiter = '#', value = {
      "Problem Solved\\nFound Plan:\\n0.0: (drive home work)\\nMetric (Search):1.0 # # 0 # SOLVED",
      "Grounding..\\nUnsolvable Problem                                         # # 0 # UNSOLVABLE",
      "h(I):2.0\\nProblem unsolvable\\nMetric (Search):-1.0                      # # 0 # UNSOLVABLE",
      "Grammar is violated\\nUnsolvable Problem         # line 1:45 no viable alternative # 0 # ERROR",
      "Unsolvable Problem   # SEVERE: null\\njava.io.FileNotFoundException: domain.pddl  # 0 # ERROR",
      "Grounding..          # Exception in thread main java.lang.OutOfMemoryError: heap # 1 # MEMORY_LIMIT",
      "Error: Unable to access jarfile                                            # # 1 # ERROR",
      "Domain parsed                                                              # # 0 # ERROR",
      "Problem unsolvable                                                         # # 3 # ERROR",
  })
  void readsTheOutput(String stdout, String stderr, int code, String expected) throws IOException {
    String err = stderr == null ? "" : stderr;
    if (expected.equals("ERROR")) {
      PlanningException error = assertThrows(PlanningException.class,
          () -> runFake(stdout, err, code, EnhspPlanner.DEFAULT_SEARCH));
      assertTrue(error.getMessage().startsWith("ENHSP"), error.getMessage());
      assertTrue(error.getMessage().contains("last lines"), "carries the output: " + error.getMessage());
      return;
    }
    PlanningResult result = runFake(stdout, err, code, EnhspPlanner.DEFAULT_SEARCH);
    if (expected.equals("SOLVED")) {
      Plan plan = assertInstanceOf(PlanningResult.Solved.class, result).plan();
      assertEquals(List.of(PlanStep.of("Drive", "Home", "Work")), plan.steps());
      assertEquals(OptionalDouble.of(1.0), plan.cost(), "the cost is ENHSP's metric");
    } else {
      assertEquals(expected, assertInstanceOf(PlanningResult.NoPlan.class, result).reason().name());
    }
  }

  @Test
  void anExhaustedSearchWithHelpfulActionsProvesNothing() throws IOException {
    PlanningResult result = runFake("Problem unsolvable", "", 0, List.of("-s", "gbfs", "-ha", "true"));
    assertEquals(PlanningResult.NoPlanReason.INCOMPLETE,
        assertInstanceOf(PlanningResult.NoPlan.class, result).reason());
  }

  @Test
  void aMissingJarSaysSo() {
    EnhspPlanner planner = EnhspPlanner.builder().jar(scripts.resolve("nowhere.jar")).build();
    PlanningException error = assertThrows(PlanningException.class,
        () -> planner.plan(Tasks.domain(), Tasks.solvable()));
    assertTrue(error.getMessage().contains("nowhere.jar"), error.getMessage());
  }

  @Test
  void aMissingInstallationSaysHowToInstall() {
    org.junit.jupiter.api.Assumptions.assumeTrue(System.getenv(EnhspPlanner.JAR_VARIABLE) == null,
        "PDDLS_ENHSP is set, so Python is not asked");
    EnhspPlanner planner = EnhspPlanner.builder().python(scripts.resolve("no-python")).build();
    PlanningException error = assertThrows(PlanningException.class,
        () -> planner.plan(Tasks.domain(), Tasks.solvable()));
    assertTrue(error.getMessage().contains("pip install up-enhsp"), error.getMessage());
    assertTrue(error.getMessage().contains(EnhspPlanner.JAR_VARIABLE), error.getMessage());
  }

  @Test
  void runsOnTheCurrentJvmByDefault() {
    Path java = EnhspPlanner.builder().build().java();
    assertTrue(Files.isExecutable(java), java + " is executable");
  }
}
