package org.pddls.cli;

import java.nio.file.Path;
import java.time.Duration;
import java.util.Locale;
import org.pddls.planner.EmbeddedPlanner;
import org.pddls.planner.Planner;
import org.pddls.planner.PlannerSettings;
import org.pddls.planner.SearchAlgorithm;
import org.pddls.planner.external.CommandPlanner;
import org.pddls.planner.external.EnhspPlanner;
import org.pddls.planner.external.FastDownwardPlanner;
import picocli.CommandLine.Option;

/** Which planner {@code pddls plan} runs, and its limits. */
final class PlannerOptions {

  @Option(names = "--planner", paramLabel = "NAME", defaultValue = "embedded",
      description = "embedded (default; nothing to install), fast-downward, enhsp or command.")
  String planner;

  @Option(names = "--planner-path", paramLabel = "PATH",
      description = "Fast Downward's fast-downward.py or ENHSP's jar (default: $PDDLS_FAST_DOWNWARD /"
          + " $PDDLS_ENHSP, then what 'pip install up-fast-downward' / 'up-enhsp' installed).")
  Path plannerPath;

  @Option(names = "--planner-command", paramLabel = "TEMPLATE",
      description = "With --planner command: the command line, with {domain}, {problem} and {plan}"
          + " (the plan file it writes; without {plan} the plan is read from its stdout).")
  String command;

  @Option(names = "--search-timeout", paramLabel = "SECONDS", converter = Seconds.class,
      description = "Time limit of the planner alone (default: what is left of --timeout).")
  Duration searchTimeout;

  @Option(names = "--optimal",
      description = "Optimal plans (cost): A* with an admissible heuristic (embedded), seq-opt-lmcut"
          + " (fast-downward), an admissible search (enhsp).")
  boolean optimal;

  @Option(names = "--search", paramLabel = "ALGORITHM",
      description = "Embedded planner: greedy (default; best-first with h_FF and helpful actions), wastar"
          + " (weighted A* with h_FF, see --weight) or astar (optimal, as --optimal).")
  String search;

  @Option(names = "--weight", paramLabel = "W", defaultValue = "2",
      description = "Embedded planner, --search wastar: f = g + W*h (default: ${DEFAULT-VALUE}).")
  double weight;

  @Option(names = "--max-states", paramLabel = "N", defaultValue = "5000000",
      description = "Embedded planner: the most states it stores before giving up (default: ${DEFAULT-VALUE}).")
  long maxStates;

  /** --search, with --optimal meaning astar; null (an error reported) when they disagree or are unknown. */
  private SearchAlgorithm algorithm(Reporter reporter) {
    if (search == null) {
      return optimal ? SearchAlgorithm.ASTAR : SearchAlgorithm.GREEDY;
    }
    SearchAlgorithm chosen = switch (search.toLowerCase(Locale.ROOT)) {
      case "greedy" -> SearchAlgorithm.GREEDY;
      case "wastar" -> SearchAlgorithm.WEIGHTED_ASTAR;
      case "astar" -> SearchAlgorithm.ASTAR;
      default -> null;
    };
    if (chosen == null) {
      reporter.error("--search", "bad-search", "unknown search '" + search + "'", "use greedy, wastar or astar");
    } else if (optimal && chosen != SearchAlgorithm.ASTAR) {
      reporter.error("--optimal", "bad-planner-option", "--optimal is --search astar, not " + search, "");
      return null;
    }
    return chosen;
  }

  /**
   * The planner asked for, given at most {@code remaining} (what is left of the command's deadline); null
   * (errors reported) on a bad option.
   */
  Planner planner(Duration remaining, Reporter reporter) {
    if (maxStates < 1) {
      reporter.error("--max-states", "bad-max-states", "--max-states must be positive", "");
      return null;
    }
    Duration timeout = searchTimeout == null || searchTimeout.compareTo(remaining) > 0 ? remaining : searchTimeout;
    timeout = timeout.compareTo(Duration.ofMillis(1)) < 0 ? Duration.ofMillis(1) : timeout;
    String name = planner.toLowerCase(Locale.ROOT);
    if (search != null && !name.equals("embedded")) {
      reporter.error("--search", "bad-planner-option", "--search is an option of the embedded planner",
          "configure " + planner + " with its own options, or drop --search");
      return null;
    }
    if (command != null && !name.equals("command")) {
      reporter.error("--planner-command", "bad-planner-option", "--planner-command needs --planner command", "");
      return null;
    }
    switch (name) {
      case "embedded" -> {
        if (plannerPath != null) {
          reporter.error("--planner-path", "bad-planner-option",
              "the embedded planner has no path", "drop --planner-path or choose --planner fast-downward|enhsp");
          return null;
        }
        SearchAlgorithm algorithm = algorithm(reporter);
        if (algorithm == null) {
          return null;
        }
        if (!(weight >= 1) || weight > 1e6) {
          reporter.error("--weight", "bad-weight", "the weight must be at least 1", "e.g. --weight 2");
          return null;
        }
        return EmbeddedPlanner.create(PlannerSettings.builder()
            .search(algorithm).weight(weight).timeout(timeout).maxStates(maxStates).build());
      }
      case "fast-downward" -> {
        FastDownwardPlanner.Builder b = FastDownwardPlanner.builder().optimal(optimal).timeout(timeout);
        if (plannerPath != null) {
          b.executable(plannerPath);
        }
        return b.build();
      }
      case "enhsp" -> {
        EnhspPlanner.Builder b = EnhspPlanner.builder().optimal(optimal).timeout(timeout);
        if (plannerPath != null) {
          b.jar(plannerPath);
        }
        return b.build();
      }
      case "command" -> {
        if (command == null || command.isBlank()) {
          reporter.error("--planner", "bad-planner-option", "--planner command needs --planner-command TEMPLATE",
              "e.g. --planner-command 'my-planner {domain} {problem} {plan}'");
          return null;
        }
        try {
          return CommandPlanner.builder(command).timeout(timeout).build();
        } catch (IllegalArgumentException e) {
          reporter.error("--planner-command", "bad-planner-command", e.getMessage(), "");
          return null;
        }
      }
      default -> {
        reporter.error("--planner", "bad-planner", "unknown planner '" + planner + "'",
            "use embedded, fast-downward, enhsp or command");
        return null;
      }
    }
  }
}
