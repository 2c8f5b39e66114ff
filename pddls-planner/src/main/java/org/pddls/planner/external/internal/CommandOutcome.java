package org.pddls.planner.external.internal;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.pddls.planner.PlanningException;
import org.pddls.planner.PlanningResult;
import org.pddls.planner.PlanningResult.NoPlanReason;
import org.pddls.planner.PlanningStatistics;

/**
 * Reads the outcome of an arbitrary planner command: an exit code the settings map to a reason means no
 * plan; any other non-zero code is an error; exit 0 means a plan, read from the plan file (the last of
 * an anytime series) or, when the template names none, from the step lines of stdout.
 */
public final class CommandOutcome {

  private CommandOutcome() {}

  /** @param planFile the file {@code {plan}} stands for, or null when the plan is on stdout */
  public static PlanningResult interpret(ProcessOutcome outcome, Path planFile, PlanReader reader, String program,
      Duration timeout, Map<Integer, NoPlanReason> exitCodes) {
    PlanningStatistics statistics = PlanningStatistics.wallTime(outcome.wallTime());
    if (outcome.timedOut()) {
      return new PlanningResult.NoPlan(NoPlanReason.TIME_LIMIT,
          program + " found no plan within " + ExternalRun.format(timeout), List.of(), statistics);
    }
    NoPlanReason reason = exitCodes.get(outcome.exitCode());
    if (reason != null) {
      return new PlanningResult.NoPlan(reason, program + " exited with code " + outcome.exitCode(), List.of(),
          statistics);
    }
    if (outcome.exitCode() != 0) {
      throw new PlanningException(program + " failed with exit code " + outcome.exitCode() + "\n"
          + outcome.outputTail());
    }
    if (planFile != null) {
      Optional<Path> file = PlanFiles.latest(planFile);
      if (file.isEmpty()) {
        return new PlanningResult.NoPlan(NoPlanReason.INCOMPLETE,
            program + " exited with code 0 without writing a plan", List.of(), statistics);
      }
      return new PlanningResult.Solved(reader.readFile(file.get(), program), statistics);
    }
    String steps = PlanReader.stepLines(OutputTail.read(outcome.stdout()));
    if (steps.isBlank()) {
      return new PlanningResult.NoPlan(NoPlanReason.INCOMPLETE,
          program + " exited with code 0 without printing a plan", List.of(), statistics);
    }
    return new PlanningResult.Solved(reader.parse(steps, "stdout", program), statistics);
  }
}
