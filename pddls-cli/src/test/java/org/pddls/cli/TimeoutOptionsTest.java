package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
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
}
