package org.pddls.cli;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Locale;
import org.pddls.planner.Planner;
import org.pddls.planner.PlannerOption;
import org.pddls.planner.PlannerProvider;
import org.pddls.planner.PlannerRegistry;
import org.pddls.planner.PlannerRequest;
import org.pddls.planner.PlannerSettings;
import org.pddls.planner.SearchAlgorithm;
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
      description = "Embedded planner: lama (default; lama-first: h_FF and landmark counts alternated), greedy"
          + " (best-first with h_FF and helpful actions), wastar (weighted A* with h_FF, see --weight)"
          + " or astar (optimal, as --optimal).")
  String search;

  @Option(names = "--weight", paramLabel = "W", defaultValue = "2",
      description = "Embedded planner, --search wastar: f = g + W*h (default: ${DEFAULT-VALUE}).")
  double weight;

  @Option(names = "--anytime",
      description = "Embedded planner: after the first plan keep searching until the timeout (weighted A*"
          + " restarted with weights 5, 3, 2, 1, as LAMA), printing each better plan; the last is the answer.")
  boolean anytime;

  /** Where an anytime search's better plans go; set by the command before it asks for the planner. */
  java.util.function.Consumer<org.pddls.core.plan.Plan> betterPlans = plan -> { };

  @Option(names = "--max-states", paramLabel = "N",
      description = "Embedded planner: the most states it stores before giving up (default: no limit;"
          + " --max-memory bounds the search).")
  Long maxStates;

  @Option(names = "--max-memory", paramLabel = "SIZE", defaultValue = "75%",
      description = "Embedded planner: the heap its search may fill before giving up, a share of the JVM's"
          + " heap (N%) or a size (512m, 2g) (default: ${DEFAULT-VALUE}).")
  String maxMemory;

  /** --search, with --optimal meaning astar; null (an error reported) when they disagree or are unknown. */
  private SearchAlgorithm algorithm(Reporter reporter) {
    if (search == null) {
      return optimal ? SearchAlgorithm.ASTAR : PlannerSettings.DEFAULT_SEARCH;
    }
    SearchAlgorithm chosen = switch (search.toLowerCase(Locale.ROOT)) {
      case "greedy" -> SearchAlgorithm.GREEDY;
      case "lama" -> SearchAlgorithm.LAMA;
      case "wastar" -> SearchAlgorithm.WEIGHTED_ASTAR;
      case "astar" -> SearchAlgorithm.ASTAR;
      default -> null;
    };
    if (chosen == null) {
      reporter.error("--search", "bad-search", "unknown search '" + search + "'", "use greedy, lama, wastar or astar");
    } else if (optimal && chosen != SearchAlgorithm.ASTAR) {
      reporter.error("--optimal", "bad-planner-option", "--optimal is --search astar, not " + search, "");
      return null;
    }
    return chosen;
  }

  /**
   * The planner asked for, with its provider, given at most {@code remaining} (what is left of the command's
   * deadline); null (errors reported) on a bad option.
   */
  Chosen planner(Duration remaining, Reporter reporter) {
    if (maxStates != null && maxStates < 1) {
      reporter.error("--max-states", "bad-max-states", "--max-states must be positive", "");
      return null;
    }
    long memory = MemorySize.bytes(maxMemory);
    if (memory < 1) {
      reporter.error("--max-memory", "bad-max-memory", "cannot read --max-memory '" + maxMemory + "'",
          "a share of the heap from 1% to 100% (75%) or a size (512m, 2g)");
      return null;
    }
    Duration timeout = searchTimeout == null || searchTimeout.compareTo(remaining) > 0 ? remaining : searchTimeout;
    timeout = timeout.compareTo(Duration.ofMillis(1)) < 0 ? Duration.ofMillis(1) : timeout;
    PlannerProvider provider = PlannerRegistry.find(planner).orElse(null);
    if (search != null && !accepts(provider, PlannerOption.SEARCH)) {
      reporter.error("--search", "bad-planner-option", "--search is an option of the embedded planner",
          "configure " + planner + " with its own options, or drop --search");
      return null;
    }
    if (anytime && !accepts(provider, PlannerOption.SEARCH)) {
      reporter.error("--anytime", "bad-planner-option", "--anytime is an option of the embedded planner",
          "drop --anytime or choose --planner embedded");
      return null;
    }
    if (anytime && optimal) {
      reporter.error("--anytime", "bad-planner-option", "--optimal plans are optimal already", "drop --anytime");
      return null;
    }
    if (command != null && !accepts(provider, PlannerOption.COMMAND)) {
      reporter.error("--planner-command", "bad-planner-option", "--planner-command needs --planner command", "");
      return null;
    }
    if (provider == null) {
      reporter.error("--planner", "bad-planner", "unknown planner '" + planner + "'",
          "use " + names(PlannerRegistry.builtInNames()));
      return null;
    }
    if (plannerPath != null && !accepts(provider, PlannerOption.PATH)) {
      reporter.error("--planner-path", "bad-planner-option",
          "the " + provider.name() + " planner has no path",
          "drop --planner-path or choose --planner fast-downward|enhsp");
      return null;
    }
    PlannerRequest.Builder request = PlannerRequest.builder().timeout(timeout).optimal(optimal).path(plannerPath)
        .maxMemory(memory);
    if (maxStates != null) {
      request.maxStates(maxStates);
    }
    if (accepts(provider, PlannerOption.SEARCH)) {
      SearchAlgorithm algorithm = algorithm(reporter);
      if (algorithm == null) {
        return null;
      }
      if (!(weight >= 1) || weight > 1e6) {
        reporter.error("--weight", "bad-weight", "the weight must be at least 1", "e.g. --weight 2");
        return null;
      }
      request.search(algorithm).weight(weight).anytime(anytime).betterPlans(betterPlans);
    }
    if (accepts(provider, PlannerOption.COMMAND)) {
      if (command == null || command.isBlank()) {
        reporter.error("--planner", "bad-planner-option", "--planner command needs --planner-command TEMPLATE",
            "e.g. --planner-command 'my-planner {domain} {problem} {plan}'");
        return null;
      }
      request.command(command);
    }
    try {
      return new Chosen(provider, provider.create(request.build()));
    } catch (IllegalArgumentException e) {
      if (accepts(provider, PlannerOption.COMMAND)) {
        reporter.error("--planner-command", "bad-planner-command", e.getMessage(), "");
      } else {
        reporter.error("--planner", "bad-planner-option", e.getMessage(), "");
      }
      return null;
    }
  }

  /** A planner and the provider that made it (for its name and its refusal hint). */
  record Chosen(PlannerProvider provider, Planner planner) {}

  private static boolean accepts(PlannerProvider provider, PlannerOption option) {
    return provider != null && provider.options().contains(option);
  }

  /** "a, b, c or d". */
  private static String names(List<String> names) {
    return names.size() == 1 ? names.get(0)
        : String.join(", ", names.subList(0, names.size() - 1)) + " or " + names.get(names.size() - 1);
  }
}
