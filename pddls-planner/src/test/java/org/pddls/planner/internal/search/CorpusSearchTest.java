package org.pddls.planner.internal.search;

import org.pddls.core.testing.CorpusManifest;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;

import java.io.IOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.stream.Stream;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;
import org.pddls.planner.PlannerSettings;
import org.pddls.planner.SearchAlgorithm;
import org.pddls.planner.internal.ground.Grounder;
import org.pddls.planner.internal.ground.Grounding;

/**
 * End to end on IPC problems of the corpus (System property {@code pddls.corpus}): parse, ground,
 * search; every plan is replayed on the ground task. Prints the search time and states/s.
 */
class CorpusSearchTest {

  /** Small problems every build runs: a second or less each. */
  static Stream<Arguments> quick() {
    return problems(
        "ipc-2000--blocks-strips-typed/instance-6.pddl GREEDY",
        "ipc-1998--gripper-round-1-strips/instance-3.pddl GREEDY",
        "ipc-2000--logistics-strips-typed/instance-3.pddl GREEDY",
        "ipc-2000--elevator-adl-full-typed/instance-3.pddl GREEDY",
        "ipc-2008--elevator-sequential-satisficing-strips/instance-1.pddl GREEDY",
        "ipc-2000--blocks-strips-typed/instance-2.pddl WEIGHTED_ASTAR",
        "ipc-1998--gripper-round-1-strips/instance-1.pddl ASTAR",
        "ipc-2000--blocks-strips-untyped/instance-3.pddl ASTAR",
        "ipc-1998--logistics-round-1-strips/instance-31.pddl GREEDY",
        "ipc-2002--depots-strips-automatic/instance-3.pddl GREEDY",
        "ipc-2002--satellite-strips-automatic/instance-3.pddl GREEDY",
        "ipc-2004--pipesworld-no-tankage-nontemporal-strips/instance-3.pddl GREEDY",
        "ipc-2008--sokoban-sequential-satisficing-strips/instance-1.pddl GREEDY",
        "ipc-2002--freecell-strips-automatic/instance-2.pddl GREEDY");
  }

  /** Larger problems, for figures rather than for every build. */
  static Stream<Arguments> larger() {
    return problems(
        "ipc-2011--barman-sequential-satisficing/instance-1.pddl GREEDY",
        "ipc-2011--barman-sequential-satisficing/instance-2.pddl GREEDY",
        "ipc-2008--sokoban-sequential-satisficing-strips/instance-3.pddl GREEDY",
        "ipc-2002--depots-strips-automatic/instance-2.pddl WEIGHTED_ASTAR",
        "ipc-2000--blocks-strips-typed/instance-6.pddl ASTAR");
  }

  @ParameterizedTest(name = "{1}: {0}")
  @MethodSource("quick")
  void solvesQuickly(String problem, SearchAlgorithm algorithm) throws IOException {
    solve(problem, algorithm);
  }

  @Tag("slow")
  @ParameterizedTest(name = "{1}: {0}")
  @MethodSource("larger")
  void solvesLarger(String problem, SearchAlgorithm algorithm) throws IOException {
    solve(problem, algorithm);
  }

  private static void solve(String problem, SearchAlgorithm algorithm) throws IOException {
    CorpusManifest.Pair pair = CorpusManifest.require().pair(problem);
    Path problemFile = pair.problem();
    Path domainFile = pair.domain();
    PddlParser parser = PddlParser.create();
    Domain domain = parser.parseDomain(domainFile, new DiagnosticCollector(ErrorHandler.silent()));
    Problem task = parser.parseProblem(problemFile, new DiagnosticCollector(ErrorHandler.silent()));
    long t0 = System.nanoTime();
    Grounding grounding = Grounder.ground(domain, task);
    long t1 = System.nanoTime();
    assertFalse(grounding.provenUnsolvable(), () -> "grounder: " + grounding.unreachableGoals());
    SearchResult result = Search.run(grounding.task(),
        PlannerSettings.builder().search(algorithm).timeout(Duration.ofSeconds(60)).build());
    long t2 = System.nanoTime();
    SearchResult.Found found = assertInstanceOf(SearchResult.Found.class, result, result::toString);
    Simulator.check(grounding.task(), found.actions());
    double seconds = (t2 - t1) / 1e9;
    System.out.printf("%-70s %-14s facts %6d actions %7d | ground %6.3f s search %6.3f s | plan %4d cost %6.1f"
            + " | expanded %8d evaluated %8d | %.0f evaluated/s%n",
        problem, algorithm, grounding.task().facts().size(), grounding.task().actions().size(),
        (t1 - t0) / 1e9, seconds, found.actions().length, found.cost(), found.expanded(), found.evaluated(),
        found.evaluated() / Math.max(seconds, 1e-9));
  }

  private static Stream<Arguments> problems(String... specs) {
    return Stream.of(specs).map(s -> s.split(" ")).map(s -> Arguments.of(s[0], SearchAlgorithm.valueOf(s[1])));
  }
}
