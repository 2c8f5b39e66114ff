package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine.TypeConversionException;

/** --timeout is the whole command's deadline everywhere; plan's planner alone has --search-timeout. */
class TimeoutOptionsTest {

  @Test
  void largeTimeoutsAreAcceptedAndClamped() {
    assertEquals(Seconds.MAX, new Seconds().convert("1e14"));
    assertEquals(Duration.ofMillis(500), new Seconds().convert("0.5"));
    assertThrows(TypeConversionException.class, () -> new Seconds().convert("0"));
    assertThrows(TypeConversionException.class, () -> new Seconds().convert("NaN"));
    List<String> args = new ArrayList<>(List.of("resolve", "--quiet", "--timeout", "1e14"));
    args.addAll(Fixtures.example("stacking"));
    CliRun r = CliRun.run(args.toArray(String[]::new));
    assertEquals(0, r.exitCode(), r::toString);
  }

  @Test
  void planTakesTheDeadlineAndTheSearchTimeout() {
    String domain = Fixtures.path("stacking", "domain.pddls");
    String problem = Fixtures.path("stacking", "problem.pddls");
    CliRun r = CliRun.run("plan", "--quiet", "--domain", domain, "--problem", problem, "--timeout", "1e14",
        "--search-timeout", "30");
    assertEquals(0, r.exitCode(), r::toString);
    assertTrue(r.out().contains("("), r::toString);
  }

  @Test
  void theOldReasoningTimeoutStillWorksWithAWarning() {
    List<String> args = new ArrayList<>(List.of("plan", "--quiet", "--reasoning-timeout", "60"));
    args.addAll(Fixtures.example("stacking"));
    CliRun r = CliRun.run(args.toArray(String[]::new));
    assertEquals(0, r.exitCode(), r::toString);
    assertTrue(r.err().contains("warning: --reasoning-timeout is deprecated") && r.err().contains("[deprecated-option]"),
        r::toString);
  }

  /**
   * The deadline ends the stages that do not bound their own work too: a deadline of a millisecond passes
   * while a problem of 20,000 objects is parsed, and the command ends there with the timeout, at the file.
   */
  @Test
  void aDeadlinePassedWhileParsingEndsTheCommand(@TempDir Path dir) throws Exception {
    StringBuilder text = new StringBuilder("(define (problem big) (:domain stacking) (:objects");
    for (int i = 0; i < 20_000; i++) {
      text.append(" o").append(i);
    }
    text.append(" - thing) (:init (on-table o0) (clear o0)) (:goal (on-table o0)))");
    Path big = Files.writeString(dir.resolve("big.pddl"), text);
    String domain = Fixtures.path("stacking", "domain.pddls");
    List<List<String>> commands = List.of(
        List.of("plan", "--quiet", "--domain", domain, "--problem", big.toString(), "--timeout", "0.001"),
        List.of("resolve", "--quiet", "--domain", domain, "--problem", big.toString(), "--timeout", "0.001",
            "--out", dir.resolve("out").toString()));
    for (List<String> command : commands) {
      CliRun r = CliRun.run(command.toArray(String[]::new));
      assertEquals(2, r.exitCode(), r::toString);
      // At the file, and at the line and column the parse had got to.
      assertTrue(java.util.regex.Pattern.compile(java.util.regex.Pattern.quote(big.toString()) + ":1:\\d+: error: "
          + java.util.regex.Pattern.quote("parsing " + big + " did not finish by the deadline of 0.001 s"
              + " (raise --timeout or give a smaller input) [timeout]")).matcher(r.err()).find(), r::toString);
    }
    assertTrue(Files.notExists(dir.resolve("out")), "nothing written");
  }
}
