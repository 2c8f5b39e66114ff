package org.pddls.server;

import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import org.pddls.planner.Planner;
import org.pddls.planner.PlannerOption;
import org.pddls.planner.PlannerProvider;
import org.pddls.planner.PlannerRequest;
import org.pddls.planner.UnsupportedFeatureException;
import org.pddls.planner.external.CommandPlanner;
import org.pddls.planner.external.CommandTemplate;

/**
 * A planner installed on the test server's class path: a shell that starts a long {@code sleep} as its child
 * and writes both process ids to {@link #pids}, then waits. It stands for an external planner whose process
 * tree a cancellation must kill.
 */
public final class SleepingScriptPlanner implements PlannerProvider {

  public static final String NAME = "sleeping-script";
  /** Where the script writes "SHELL_PID SLEEP_PID"; set by the test before it asks for the planner. */
  static volatile Path pids;

  @Override
  public String name() {
    return NAME;
  }

  @Override
  public Set<PlannerOption> options() {
    return Set.of();
  }

  @Override
  public String refusalHint(UnsupportedFeatureException refusal) {
    return "";
  }

  @Override
  public Planner create(PlannerRequest request) {
    String file = pids.toString();
    String script = "sleep 120 & echo $$ $! > '" + file + ".tmp' && mv '" + file + ".tmp' '" + file + "'; wait";
    return CommandPlanner.builder(CommandTemplate.of(List.of("sh", "-c", script, NAME, "{domain}", "{problem}")))
        .name(NAME).timeout(request.timeout()).build();
  }
}
