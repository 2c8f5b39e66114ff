package org.pddls.planner.validate;

import java.io.IOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import org.pddls.core.testing.ExternalToolsRun;

/**
 * VAL's verdict on a plan. VAL's {@code Validate} exits 0 even for a plan it cannot read ("Bad plan
 * description!"), so a plan is valid only when it exits 0 and says "Plan valid".
 */
public record ValVerdict(boolean valid, String output) {
  private static final Duration TIMEOUT = Duration.ofSeconds(60);

  public static ValVerdict of(Path validate, Path domain, Path problem, Path plan, Path workDir) throws IOException {
    ExternalToolsRun run = ExternalToolsRun.run(
        List.of(validate.toString(), domain.toString(), problem.toString(), plan.toString()), workDir, TIMEOUT);
    if (run.timedOut()) {
      throw new IllegalStateException("VAL's Validate timed out on " + plan);
    }
    String output = run.output();
    return new ValVerdict(run.exitCode() == 0 && output.contains("Plan valid"), output);
  }

  /** False when VAL could not read the domain or problem: then its answer is no verdict on the plan. */
  public boolean readable() {
    return !output.contains("Problem in domain definition") && !output.contains("Problem in problem definition");
  }

  /** The lines of VAL's output that say why, for a disagreement's message. */
  public String gist() {
    return output.lines().filter(line -> !line.isBlank()).limit(12).reduce("", (a, b) -> a + "\n  " + b);
  }
}
