package org.pddls.planner.external.internal;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.plan.Plan;
import org.pddls.planner.PlanningException;
import org.pddls.planner.PlanningResult;
import org.pddls.planner.UnsupportedFeatureException;
import org.pddls.planner.validate.PlanValidator;
import org.pddls.planner.validate.ValidationReport;

/**
 * The life of one external planner call, the same for every adapter: a fresh workspace with the plain
 * PDDL task, the process run there under the time and output limits, its outcome read by the adapter,
 * the plan validated against the task as the embedded planner's plans are, and the workspace deleted
 * whatever happened. A planner that writes more than its output limit, or answers with an invalid plan,
 * fails with a {@link PlanningException} naming it (and the first bad step): nothing it wrote is passed
 * on as a plan.
 */
public final class ExternalRun {

  /** What an adapter knows about its planner. */
  public interface Adapter {
    /** The planner's name in messages, e.g. "Fast Downward". */
    String program();

    /** What to do when the program cannot be started. */
    String installHint();

    /** The command line; {@code workspace} holds {@code domain.pddl} and {@code problem.pddl}. */
    List<String> command(Workspace workspace);

    /**
     * Whether the file of the workspace named {@code fileName} is read after the run (its plan, or the
     * output the answer is found in): these count against the output limit. All files by default.
     */
    default boolean read(String fileName) {
      return true;
    }

    /** Turns the finished (or killed) process into an answer, or throws a PlanningException. */
    PlanningResult interpret(ProcessOutcome outcome, Workspace workspace, PlanReader reader);
  }

  private static final PlanValidator VALIDATOR = PlanValidator.create();

  private ExternalRun() {}

  public static PlanningResult run(Adapter adapter, Domain domain, Problem problem, Duration timeout,
      Path temporaryDirectory, long maxOutputBytes) {
    PlanReader reader = new PlanReader(domain, problem);
    PlanningResult result;
    try (Workspace workspace = Workspace.create(temporaryDirectory)) {
      workspace.writeTask(domain, problem);
      List<String> command = adapter.command(workspace);
      ProcessOutcome outcome = ProcessRunner.run(command, workspace.directory(), timeout, maxOutputBytes,
          adapter::read, adapter.program(), adapter.installHint());
      if (outcome.outputExceeded()) {
        throw new PlanningException(adapter.program() + " wrote more than " + bytes(maxOutputBytes)
            + " of plan output; it was stopped and its answer refused");
      }
      result = adapter.interpret(outcome, workspace, reader);
    }
    if (result instanceof PlanningResult.Solved solved) {
      validate(adapter.program(), domain, problem, solved.plan());
    }
    return result;
  }

  /**
   * Replays the plan on the task; an invalid one is an error of the planner. A task the validator does
   * not evaluate (durative actions, for one) cannot be checked, and its plan is passed on as it is.
   */
  private static void validate(String program, Domain domain, Problem problem, Plan plan) {
    ValidationReport report;
    try {
      report = VALIDATOR.validate(domain, problem, plan);
    } catch (UnsupportedFeatureException e) {
      return;
    }
    if (!report.valid()) {
      throw new PlanningException(program + " answered a plan that is not valid: " + report.describe());
    }
  }

  /** "16 MiB" / "512 bytes", for messages. */
  static String bytes(long count) {
    return count % (1L << 20) == 0 ? (count >> 20) + " MiB" : count + " bytes";
  }

  /** "5 s" / "250 ms", for explanations. */
  public static String format(Duration duration) {
    long millis = duration.toMillis();
    return millis % 1000 == 0 ? (millis / 1000) + " s" : millis + " ms";
  }
}
