package org.pddls.planner.external;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import java.util.OptionalDouble;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.condition.DisabledOnOs;
import org.junit.jupiter.api.condition.EnabledOnOs;
import org.junit.jupiter.api.condition.OS;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanStep;
import org.pddls.planner.PlanningException;
import org.pddls.planner.PlanningResult.NoPlanReason;
import org.pddls.planner.PlanningResult;

/** The command template adapter, with fake planners written by the test. */
@DisabledOnOs(OS.WINDOWS)
class CommandPlannerTest {

  @TempDir Path scripts;
  @TempDir Path temporary;

  @AfterEach
  void leavesNothingBehind() throws IOException {
    assertEquals(List.of(), Scripts.contents(temporary), "the temporary directory must be deleted");
    assertEquals(List.of(), Scripts.leftoverProcesses(), "no planner process may survive its call");
  }

  private PlanningResult run(String template, Duration timeout) {
    return CommandPlanner.builder(template).name("fake").timeout(timeout).temporaryDirectory(temporary)
        .exitCode(10, NoPlanReason.UNSOLVABLE).build()
        .plan(Tasks.domain(), Tasks.solvable());
  }

  private String script(String body) throws IOException {
    return "'" + Scripts.write(scripts, "fake planner", body) + "'";
  }

  @Test
  void readsThePlanFromThePlanFile() throws IOException {
    // The task arrives lower-cased (PDDL is case-insensitive, some planners are not).
    String planner = script("grep -q 'drive' \"$1\" && grep -q 'work' \"$2\" || exit 5\n"
        + "grep -q '[A-Z]' \"$1\" \"$2\" && exit 6\n"
        + "printf '; found by a fake\\n(DRIVE HOME WORK)\\n; cost = 7\\n' > \"$3\"");
    Plan plan = assertInstanceOf(PlanningResult.Solved.class,
        run(planner + " {domain} {problem} {plan}", Duration.ofSeconds(20))).plan();
    assertEquals(List.of(PlanStep.of("Drive", "Home", "Work")), plan.steps());
    assertEquals("(Drive Home Work)", plan.steps().get(0).toString(), "names spelled as in the domain");
    assertEquals(OptionalDouble.of(7), plan.cost());
  }

  @Test
  void readsThePlanFromStdoutWithoutAPlanPlaceholder() throws IOException {
    String planner = script("echo 'searching...'\necho 'found plan:'\necho '0: (drive home work) [1]'\n"
        + "echo '; cost = 1'\necho 'done (in 0.1 s)'");
    Plan plan = assertInstanceOf(PlanningResult.Solved.class,
        run(planner + " {domain} {problem}", Duration.ofSeconds(20))).plan();
    assertEquals(List.of(PlanStep.of("Drive", "Home", "Work")), plan.steps());
  }

  /** Lone CRs and CRLFs end lines on stdout as they do in a plan file. */
  @Test
  void readsStdoutWhateverItsLineEnds() throws IOException {
    String planner = script("printf 'searching...\\r(drive home work)\\r; cost = 1\\r\\ndone\\r'");
    Plan plan = assertInstanceOf(PlanningResult.Solved.class,
        run(planner + " {domain} {problem}", Duration.ofSeconds(20))).plan();
    assertEquals(List.of(PlanStep.of("Drive", "Home", "Work")), plan.steps());
    assertEquals(OptionalDouble.of(1), plan.cost());
  }

  @Test
  void runsInTheWorkspaceSoRelativeOutputIsCleanedUp() throws IOException {
    String planner = script("pwd > where.txt; echo litter > litter.txt; echo '(drive home work)' > \"$3\"");
    assertInstanceOf(PlanningResult.Solved.class, run(planner + " {domain} {problem} {plan}", Duration.ofSeconds(20)));
  }

  @Test
  void takesTheLastPlanOfAnAnytimeSeries() throws IOException {
    String planner = script("echo '(drive home work)' > \"$3.1\"; printf '(drive home work)\\n; cost = 2\\n' > \"$3.2\"");
    Plan plan = assertInstanceOf(PlanningResult.Solved.class,
        run(planner + " {domain} {problem} {plan}", Duration.ofSeconds(20))).plan();
    assertEquals(OptionalDouble.of(2), plan.cost());
  }

  @Test
  void aRelativeProgramPathIsRelativeToTheCurrentDirectory() throws IOException {
    Path script = Scripts.write(scripts, "relative-planner", "echo '(drive home work)' > \"$3\"");
    Path relative = Path.of("").toAbsolutePath().relativize(script);
    assertInstanceOf(PlanningResult.Solved.class,
        run("'" + relative + "' {domain} {problem} {plan}", Duration.ofSeconds(20)));
  }

  @Test
  void aMappedExitCodeIsANoPlanReason() throws IOException {
    PlanningResult result = run(script("exit 10") + " {domain} {problem} {plan}", Duration.ofSeconds(20));
    assertEquals(NoPlanReason.UNSOLVABLE, assertInstanceOf(PlanningResult.NoPlan.class, result).reason());
  }

  @Test
  void exitZeroWithoutAPlanProvesNothing() throws IOException {
    PlanningResult result = run(script("echo 'no solution'") + " {domain} {problem}", Duration.ofSeconds(20));
    assertEquals(NoPlanReason.INCOMPLETE, assertInstanceOf(PlanningResult.NoPlan.class, result).reason());
  }

  @Test
  void anErrorCarriesTheEndOfTheOutput() throws IOException {
    String planner = script("echo 'parsing...'; echo 'syntax error in domain, line 3' >&2; exit 2");
    PlanningException error = assertThrows(PlanningException.class,
        () -> run(planner + " {domain} {problem} {plan}", Duration.ofSeconds(20)));
    assertTrue(error.getMessage().contains("exit code 2"), error.getMessage());
    assertTrue(error.getMessage().contains("syntax error in domain, line 3"), error.getMessage());
    assertTrue(error.getMessage().contains("parsing..."), error.getMessage());
  }

  @Test
  void aHugeOutputDoesNotBlockThePlanner() throws IOException {
    // 20 MB on each stream: far beyond any pipe buffer.
    String planner = script("yes 'noise noise noise noise noise noise noise' | head -c 20000000\n"
        + "yes 'more noise' | head -c 20000000 >&2\necho '(drive home work)' > \"$3\"");
    assertInstanceOf(PlanningResult.Solved.class, run(planner + " {domain} {problem} {plan}", Duration.ofSeconds(60)));
  }

  @Test
  void aTimeoutKillsTheWholeProcessTree() throws IOException {
    // A child and a grandchild that would outlive a kill of the script alone.
    String planner = script("sh -c 'sleep 60 & sleep 60; wait' &\nsleep 60\nwait");
    long start = System.nanoTime();
    PlanningResult result = run(planner + " {domain} {problem} {plan}", Duration.ofMillis(500));
    Duration took = Duration.ofNanos(System.nanoTime() - start);
    assertEquals(NoPlanReason.TIME_LIMIT, assertInstanceOf(PlanningResult.NoPlan.class, result).reason());
    assertTrue(took.compareTo(Duration.ofSeconds(10)) < 0, "returned after " + took);
  }

  @Test
  @EnabledOnOs(OS.LINUX)
  void aBackgroundChildThatIgnoresTermDiesWithThePlannersRun() throws Exception {
    // Adopted by init once the script exits, the child is no descendant of it any more: only its process
    // group still ties it to the planner.
    Path pidFile = scripts.resolve("child.pid");
    String planner = script("(trap '' TERM; exec sleep 300) &\necho $! > '" + pidFile + "'\n"
        + "echo '(drive home work)'");
    assertInstanceOf(PlanningResult.Solved.class, run(planner + " {domain} {problem}", Duration.ofSeconds(20)));
    long pid = Long.parseLong(Files.readString(pidFile).trim());
    Optional<ProcessHandle> child = ProcessHandle.of(pid);
    long until = System.nanoTime() + Duration.ofSeconds(10).toNanos();
    while (child.isPresent() && child.get().isAlive() && !zombie(pid) && System.nanoTime() < until) {
      Thread.sleep(20);
    }
    assertTrue(child.isEmpty() || !child.get().isAlive() || zombie(pid), "the child " + pid + " still runs");
  }

  private static boolean zombie(long pid) {
    try {
      String stat = Files.readString(Path.of("/proc", Long.toString(pid), "stat"));
      return stat.charAt(stat.lastIndexOf(')') + 2) == 'Z';
    } catch (IOException e) {
      return true;
    }
  }

  @Test
  void aMissingProgramSaysWhichCommand() {
    PlanningException error = assertThrows(PlanningException.class,
        () -> run("/no/such/planner {domain} {problem}", Duration.ofSeconds(20)));
    assertTrue(error.getMessage().contains("/no/such/planner"), error.getMessage());
  }

  @Test
  void exitCodeZeroCannotBeMapped() {
    assertThrows(IllegalArgumentException.class,
        () -> CommandPlanner.builder("p {domain} {problem}").exitCode(0, NoPlanReason.UNSOLVABLE));
  }

  @Test
  void aPlanOfActionsThatDoNotExistIsAnErrorNamingThePlannerAndTheStep() throws IOException {
    String planner = script("echo '(drive home work)'; echo '(fly work shop)'");
    PlanningException error = assertThrows(PlanningException.class,
        () -> run(planner + " {domain} {problem}", Duration.ofSeconds(20)));
    assertTrue(error.getMessage().startsWith("planner 'fake'"), error.getMessage());
    assertTrue(error.getMessage().contains("step 2 (fly Work Shop): unknown action"), error.getMessage());
  }

  @Test
  void aPlanThatMissesTheGoalIsAnError() throws IOException {
    String planner = script("printf '; cost = 0\\n' > \"$3\"");
    PlanningException error = assertThrows(PlanningException.class,
        () -> run(planner + " {domain} {problem} {plan}", Duration.ofSeconds(20)));
    assertTrue(error.getMessage().contains("without reaching the goal"), error.getMessage());
  }

  @Test
  void aHugePlanOnStdoutIsStoppedAtTheOutputLimit() throws IOException {
    // 50 MB of steps: read as a plan, this would be millions of steps.
    String planner = script("yes '(drive home work)' | head -c 50000000");
    PlanningException error = assertThrows(PlanningException.class,
        () -> run(planner + " {domain} {problem}", Duration.ofSeconds(60)));
    assertTrue(error.getMessage().contains("planner 'fake' wrote more than 16 MiB of plan output"),
        error.getMessage());
  }

  @Test
  void aHugePlanFileIsStoppedAtTheLimitSetInTheBuilder() throws IOException {
    String planner = script("yes '(drive home work)' | head -c 3000000 > \"$3\"; sleep 30");
    PlanningException error = assertThrows(PlanningException.class,
        () -> CommandPlanner.builder(planner + " {domain} {problem} {plan}").name("fake")
            .timeout(Duration.ofSeconds(60)).maxOutputBytes(1 << 20).temporaryDirectory(temporary).build()
            .plan(Tasks.domain(), Tasks.solvable()));
    assertTrue(error.getMessage().contains("more than 1 MiB"), error.getMessage());
  }
}
