package org.pddls.planner.external.internal;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.pddls.core.plan.Plan;
import org.pddls.planner.PlanningException;
import org.pddls.planner.PlanningResult.NoPlanReason;
import org.pddls.planner.PlanningResult;
import org.pddls.planner.PlanningStatistics;

/**
 * Reads what ENHSP said. ENHSP exits with 0 whatever happened, so its output decides: "Problem Solved"
 * with the plan in the {@code -sp} file; "Problem unsolvable" (search exhausted) or "Unsolvable Problem"
 * (grounding found the goal unreachable); and on bad input a logged {@code SEVERE} stack trace or
 * "Grammar is violated" (after which it also prints "Unsolvable Problem", so errors are checked first).
 */
public final class EnhspOutcome {

  public static final String PROGRAM = "ENHSP";
  public static final String PLAN_FILE = "plan.txt";

  private static final Pattern METRIC = Pattern.compile("(?m)^Metric \\(Search\\):\\s*([-+0-9.eE]+)\\s*$");
  private static final List<String> ERROR_MARKS =
      List.of("SEVERE:", "Exception", "Grammar is violated", "Syntax Error", "Parsing failed", "Error:");

  private EnhspOutcome() {}

  /**
   * @param incompleteSearch the search configuration prunes (helpful actions), so an exhausted search
   *     proves nothing
   */
  public static PlanningResult interpret(ProcessOutcome outcome, Workspace workspace, PlanReader reader,
      Duration timeout, boolean incompleteSearch) {
    PlanningStatistics statistics = PlanningStatistics.wallTime(outcome.wallTime());
    if (outcome.timedOut()) {
      return new PlanningResult.NoPlan(NoPlanReason.TIME_LIMIT,
          PROGRAM + " found no plan within " + ExternalRun.format(timeout), List.of(), statistics);
    }
    String stdout = OutputTail.read(outcome.stdout());
    String output = stdout + "\n" + OutputTail.read(outcome.stderr());
    if (output.contains("java.lang.OutOfMemoryError")) {
      return new PlanningResult.NoPlan(NoPlanReason.MEMORY_LIMIT,
          PROGRAM + " ran out of memory (raise -Xmx in the JVM arguments)", List.of(), statistics);
    }
    if (stdout.contains("Problem Solved")) {
      return new PlanningResult.Solved(solvedPlan(stdout, workspace, reader), statistics);
    }
    for (String mark : ERROR_MARKS) {
      if (output.contains(mark)) {
        throw new PlanningException(PROGRAM + " failed (" + mark.replace(":", "").strip() + ")\n"
            + outcome.outputTail());
      }
    }
    if (outcome.exitCode() != 0) {
      throw new PlanningException(PROGRAM + " failed with exit code " + outcome.exitCode() + "\n"
          + outcome.outputTail());
    }
    if (stdout.contains("Unsolvable Problem")) {
      return new PlanningResult.NoPlan(NoPlanReason.UNSOLVABLE,
          PROGRAM + ": the goal is unreachable from the initial state", List.of(), statistics);
    }
    if (stdout.contains("Problem unsolvable")) {
      return incompleteSearch
          ? new PlanningResult.NoPlan(NoPlanReason.INCOMPLETE,
              PROGRAM + ": the search (with pruning) gave up", List.of(), statistics)
          : new PlanningResult.NoPlan(NoPlanReason.UNSOLVABLE,
              PROGRAM + ": the search proved the problem unsolvable", List.of(), statistics);
    }
    throw new PlanningException(PROGRAM + " ended without saying whether it found a plan\n" + outcome.outputTail());
  }

  private static Plan solvedPlan(String stdout, Workspace workspace, PlanReader reader) {
    Optional<Path> file = PlanFiles.latest(workspace.file(PLAN_FILE));
    Plan plan = file.isPresent()
        ? reader.readFile(file.get(), PROGRAM)
        // Older ENHSP versions only print the plan, after "Found Plan:".
        : reader.parse(PlanReader.stepLines(stdout), "stdout", PROGRAM);
    Matcher metric = METRIC.matcher(stdout);
    if (plan.cost().isEmpty() && metric.find()) {
      try {
        return plan.withCost(Double.parseDouble(metric.group(1)));
      } catch (NumberFormatException e) {
        return plan;
      }
    }
    return plan;
  }
}
