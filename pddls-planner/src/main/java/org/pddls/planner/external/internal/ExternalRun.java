package org.pddls.planner.external.internal;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.planner.PlanningResult;

/**
 * The life of one external planner call, the same for every adapter: a fresh workspace with the plain
 * PDDL task, the process run there under the time limit, its outcome read by the adapter, and the
 * workspace deleted whatever happened.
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

    /** Turns the finished (or killed) process into an answer, or throws a PlanningException. */
    PlanningResult interpret(ProcessOutcome outcome, Workspace workspace, PlanReader reader);
  }

  private ExternalRun() {}

  public static PlanningResult run(Adapter adapter, Domain domain, Problem problem, Duration timeout,
      Path temporaryDirectory) {
    PlanReader reader = new PlanReader(domain, problem);
    try (Workspace workspace = Workspace.create(temporaryDirectory)) {
      workspace.writeTask(domain, problem);
      List<String> command = adapter.command(workspace);
      ProcessOutcome outcome = ProcessRunner.run(command, workspace.directory(), timeout, adapter.program(),
          adapter.installHint());
      return adapter.interpret(outcome, workspace, reader);
    }
  }

  /** "5 s" / "250 ms", for explanations. */
  public static String format(Duration duration) {
    long millis = duration.toMillis();
    return millis % 1000 == 0 ? (millis / 1000) + " s" : millis + " ms";
  }
}
