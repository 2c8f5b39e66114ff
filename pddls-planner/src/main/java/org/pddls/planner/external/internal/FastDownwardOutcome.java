package org.pddls.planner.external.internal;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.pddls.core.plan.Plan;
import org.pddls.planner.PlanningException;
import org.pddls.planner.PlanningResult.NoPlanReason;
import org.pddls.planner.PlanningResult;
import org.pddls.planner.PlanningStatistics;
import org.pddls.planner.UnsupportedFeatureException;

/**
 * Reads Fast Downward's exit code, as its driver defines them in {@code driver/returncodes.py}
 * (read from Fast Downward 26.6, which up-fast-downward 1.0.0 installs: 0-3 a plan was written, 10-13
 * no plan, 20-24 a limit, 30-37 an error).
 */
public final class FastDownwardOutcome {

  public static final String PROGRAM = "Fast Downward";
  public static final String PLAN_FILE = "sas_plan";
  private static final int SEARCH_UNSUPPORTED = 34;
  private static final Pattern UNSUPPORTED = Pattern.compile("does not support ([a-z -]+)");

  private FastDownwardOutcome() {}

  /** What exit {@code code} means: a reason for no plan, empty for "a plan was written", or an error. */
  public static Meaning meaning(int code) {
    return switch (code) {
      case 0 -> Meaning.plan("success");
      case 1 -> Meaning.plan("a plan was found, then memory ran out");
      case 2 -> Meaning.plan("a plan was found, then time ran out");
      case 3 -> Meaning.plan("a plan was found, then memory and time ran out");
      case 10 -> Meaning.noPlan(NoPlanReason.UNSOLVABLE, "the translator proved the goal unreachable");
      case 11 -> Meaning.noPlan(NoPlanReason.UNSOLVABLE, "the search proved the problem unsolvable");
      case 12 -> Meaning.noPlan(NoPlanReason.INCOMPLETE, "the search (an incomplete configuration) gave up");
      case 13 -> Meaning.noPlan(NoPlanReason.INCOMPLETE, "no plan exists within the cost bound");
      case 20 -> Meaning.noPlan(NoPlanReason.MEMORY_LIMIT, "the translator ran out of memory");
      case 21 -> Meaning.noPlan(NoPlanReason.TIME_LIMIT, "the translator ran out of time");
      case 22 -> Meaning.noPlan(NoPlanReason.MEMORY_LIMIT, "the search ran out of memory");
      case 23 -> Meaning.noPlan(NoPlanReason.TIME_LIMIT, "the search ran out of time");
      case 24 -> Meaning.noPlan(NoPlanReason.MEMORY_LIMIT, "the search ran out of memory and time");
      case 30 -> Meaning.error("critical error in the translator");
      case 31 -> Meaning.error("the translator rejected the input");
      case 32 -> Meaning.error("critical error in the search");
      case 33 -> Meaning.error("the search rejected its input");
      case 34 -> Meaning.error("the search configuration does not support this problem's features");
      case 35 -> Meaning.error("critical error in the driver");
      case 36 -> Meaning.error("the driver rejected its arguments");
      case 37 -> Meaning.error("the driver does not support this");
      default -> Meaning.error(code > 128 ? "killed by signal " + (code - 128) : "unexpected exit code");
    };
  }

  /**
   * The answer for a finished or killed run. A run killed at the time limit still answers with a plan
   * when an anytime configuration had completely written one (its {@code ; cost} line comes last).
   */
  public static PlanningResult interpret(ProcessOutcome outcome, Workspace workspace, PlanReader reader,
      Duration timeout) {
    PlanningStatistics statistics = PlanningStatistics.wallTime(outcome.wallTime());
    Optional<Path> planFile = PlanFiles.latest(workspace.file(PLAN_FILE));
    if (outcome.timedOut()) {
      Optional<Path> complete = planFile.filter(FastDownwardOutcome::complete);
      if (complete.isPresent()) {
        return new PlanningResult.Solved(reader.readFile(complete.get(), PROGRAM), statistics);
      }
      return new PlanningResult.NoPlan(NoPlanReason.TIME_LIMIT,
          PROGRAM + " found no plan within " + ExternalRun.format(timeout), List.of(), statistics);
    }
    Meaning meaning = meaning(outcome.exitCode());
    if (outcome.exitCode() == SEARCH_UNSUPPORTED) {
      throw unsupported(outcome);
    }
    if (meaning.error() != null) {
      throw new PlanningException(PROGRAM + " failed with exit code " + outcome.exitCode() + " ("
          + meaning.error() + ")\n" + outcome.outputTail());
    }
    if (meaning.reason() != null) {
      return new PlanningResult.NoPlan(meaning.reason(), PROGRAM + ": " + meaning.description(), List.of(),
          statistics);
    }
    if (planFile.isEmpty()) {
      throw new PlanningException(PROGRAM + " exited with code " + outcome.exitCode() + " (" + meaning.description()
          + ") but wrote no " + PLAN_FILE + "\n" + outcome.outputTail());
    }
    Plan plan = reader.readFile(planFile.get(), PROGRAM);
    return new PlanningResult.Solved(plan, statistics);
  }

  /**
   * Exit 34: the search configuration cannot handle a feature of the task, which the search names in its
   * output ("This configuration does not support axioms!", "... conditional effects ..."). Said as the PDDL
   * requirement the user wrote, so that a caller can choose another configuration or planner.
   */
  private static UnsupportedFeatureException unsupported(ProcessOutcome outcome) {
    // Only the search's own sentence: the translator's statistics above it count axioms too.
    Matcher m = UNSUPPORTED.matcher(outcome.outputTail().toLowerCase(Locale.ROOT));
    String what = m.find() ? m.group(1) : "";
    String feature = what.contains("axiom") ? ":derived-predicates"
        : what.contains("conditional effect") ? ":conditional-effects"
        : what.contains("action cost") ? ":action-costs"
        : "a feature of this task";
    return new UnsupportedFeatureException(feature, PROGRAM + "'s search configuration does not support "
        + feature + " (exit code " + SEARCH_UNSUPPORTED + ")\n" + outcome.outputTail());
  }

  private static boolean complete(Path planFile) {
    String text = OutputTail.read(planFile).stripTrailing();
    int lastLine = text.lastIndexOf('\n');
    return text.substring(lastLine + 1).strip().startsWith(";");
  }

  /**
   * One exit code's meaning: a plan ({@code reason} and {@code error} null), no plan for a reason, or an
   * error.
   */
  public record Meaning(NoPlanReason reason, String error, String description) {
    static Meaning plan(String description) {
      return new Meaning(null, null, description);
    }

    static Meaning noPlan(NoPlanReason reason, String description) {
      return new Meaning(reason, null, description);
    }

    static Meaning error(String description) {
      return new Meaning(null, description, description);
    }
  }
}
