package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Long commands show their stages on stderr on a terminal, when asked ({@code --progress always}), and
 * never with {@code --quiet}, {@code --progress never} or (tests have no terminal) by default.
 */
class ProgressTest {

  @ParameterizedTest(name = "{0} {1} -> {2} stage lines")
  @CsvSource({
    "resolve, --progress always, true",
    "resolve, --progress auto, false",
    "resolve, --progress never, false",
    "resolve, --progress always --quiet, false",
    "plan, --progress always, true",
    "plan, --progress always --quiet, false",
    "plan, '', false",
  })
  void stagesAreShownOnlyWhenWanted(String command, String options, boolean shown) {
    List<String> args = new ArrayList<>(List.of(command));
    args.addAll(Fixtures.example("pegs-and-holes"));
    if (!options.isBlank()) {
      args.addAll(List.of(options.split(" ")));
    }
    CliRun r = CliRun.run(args.toArray(String[]::new));
    assertEquals(0, r.exitCode(), r::toString);
    boolean stages = r.err().contains("pddls " + command + ": [") && r.err().contains("] done");
    assertEquals(shown, stages, r::toString);
  }

  @ParameterizedTest
  @CsvSource({"resolve", "plan"})
  void aBadValueIsBadUsage(String command) {
    List<String> args = new ArrayList<>(List.of(command, "--progress", "sometimes"));
    args.addAll(Fixtures.example("pegs-and-holes"));
    CliRun r = CliRun.run(args.toArray(String[]::new));
    assertEquals(ExitCodes.BAD_INPUT, r.exitCode(), r::toString);
    assertTrue(r.err().contains("'sometimes' is not one of auto, always, never"), r::toString);
  }
}
