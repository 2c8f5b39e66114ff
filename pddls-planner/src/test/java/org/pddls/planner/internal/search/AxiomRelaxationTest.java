package org.pddls.planner.internal.search;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;
import org.pddls.core.testing.CorpusManifest;
import org.pddls.planner.internal.ground.Grounder;
import org.pddls.planner.internal.task.GroundTask;

/**
 * Axioms in the search and in the relaxation, as Fast Downward has them: derived facts computed in each
 * state, axioms as relaxed operators of cost 0 that are never preferred, a negated derived fact reached
 * by its negated rules or, on a cycle, for free. The heuristic values at the initial state are Fast
 * Downward's ({@code eager_greedy([ff()])}, {@code add()}, {@code hmax()}: "Initial heuristic value").
 */
class AxiomRelaxationTest {

  /**
   * h_add and h_max as Fast Downward's at the initial state; h_FF too where the relaxed plan has no tie.
   * On psr-large, {@code wait}'s existential precondition makes two copies of the action (in both
   * planners), each reaching both breakers' "not closed" at equal cost: which copy supports which is a
   * tie, broken by Fast Downward into two actions (h_FF 2 and 3) and here into one (1 for both).
   */
  @ParameterizedTest(name = "{0}")
  @CsvSource({
      "ipc-2004--psr-large-derived-predicates-adl/instance-1.pddl,     , 2, 1",
      "ipc-2004--psr-large-derived-predicates-adl/instance-2.pddl,     , 3, 1",
      "ipc-2004--psr-middle-derived-predicates-strips/instance-2.pddl, 1, 2, 1",
      "ipc-2004--psr-middle-derived-predicates-strips/instance-9.pddl, 1, 3, 1",
  })
  void corpusTasksHaveFastDownwardsValues(String problem, Double ff, double add, double max) {
    CorpusManifest.Pair pair = CorpusManifest.require().pair(problem);
    assertValues(ground(Pddl.read(pair.domain()), Pddl.read(pair.problem())), ff, add, max);
  }

  @Test
  void handWrittenTasksHaveFastDownwardsValues() {
    assertValues(ground(resource("bridges-domain.pddl"), resource("bridges-problem.pddl")), 2.0, 4, 1);
    assertValues(ground(resource("guards-domain.pddl"), resource("guards-problem.pddl")), 5.0, 6, 4);
  }

  @Test
  void derivedFactsAreRecomputedAfterEveryAction() {
    GroundTask task = ground(resource("guards-domain.pddl"), resource("guards-problem.pddl"));
    CompiledTask compiled = new CompiledTask(task);
    int safeCorridor = task.facts().indexOf("(safe corridor)");
    int watchedCorridor = task.facts().indexOf("(watched corridor)");
    int safeHall = task.facts().indexOf("(safe hall)");
    long[] state = compiled.initialWords.clone();
    assertTrue(CompiledTask.has(state, watchedCorridor));
    assertFalse(CompiledTask.has(state, safeCorridor), "negation as failure reads the complete lower layer");
    assertTrue(CompiledTask.has(state, safeHall));
    int ring = -1;
    for (int a = 0; a < task.actions().size(); a++) {
      if (task.actions().get(a).name().equals("ring") && task.actions().get(a).arguments().equals(java.util.List.of("hall", "g2"))) {
        ring = a;
      }
    }
    long[] next = new long[compiled.words];
    assertTrue(new Transition(compiled).apply(ring, state, new double[0], next, new double[0]));
    assertFalse(CompiledTask.has(next, watchedCorridor));
    assertTrue(CompiledTask.has(next, safeCorridor));
  }

  @Test
  void axiomsAreFreeAndNeverPreferred() {
    GroundTask task = ground(resource("bridges-domain.pddl"), resource("bridges-problem.pddl"));
    CompiledTask compiled = new CompiledTask(task);
    RelaxedTask relaxed = new RelaxedTask(compiled);
    FfHeuristic ff = new FfHeuristic(relaxed, CostType.ONE);
    ff.evaluate(compiled.initialWords.clone(), new double[0]);
    int preferred = 0;
    for (int a = 0; a < task.actions().size(); a++) {
      if (ff.isPreferred(a)) {
        preferred++;
        assertEquals("build", task.actions().get(a).name());
      }
    }
    assertTrue(preferred > 0);
    int axiomOperators = 0;
    for (int o = 0; o < relaxed.operatorCount; o++) {
      if (relaxed.action[o] == RelaxedTask.AXIOM) {
        axiomOperators++;
        assertEquals(0.0, ff.baseCost[o]);
      }
    }
    assertTrue(axiomOperators >= task.axioms().size());
  }

  private static void assertValues(GroundTask task, Double ff, double add, double max) {
    CompiledTask compiled = new CompiledTask(task);
    RelaxedTask relaxed = new RelaxedTask(compiled);
    long[] state = compiled.initialWords;
    double[] values = compiled.initialValues;
    if (ff != null) {
      assertEquals(ff, new FfHeuristic(relaxed, CostType.NORMAL).evaluate(state.clone(), values.clone()), "h_FF");
    }
    assertEquals(add, new AdditiveHeuristic(relaxed, CostType.NORMAL).evaluate(state.clone(), values.clone()), "h_add");
    assertEquals(max, new MaxHeuristic(relaxed, CostType.NORMAL).evaluate(state.clone(), values.clone()), "h_max");
  }

  private static GroundTask ground(String domain, String problem) {
    Domain d = PddlParser.create().parseDomain(domain, "domain.pddl", new DiagnosticCollector(ErrorHandler.silent()));
    Problem p = PddlParser.create().parseProblem(problem, "problem.pddl", new DiagnosticCollector(ErrorHandler.silent()));
    return Grounder.ground(d, p).task();
  }

  private static String resource(String name) {
    try (InputStream in = AxiomRelaxationTest.class.getResourceAsStream("/derived/" + name)) {
      return new String(in.readAllBytes(), StandardCharsets.UTF_8);
    } catch (IOException e) {
      throw new java.io.UncheckedIOException(e);
    }
  }

  /** Corpus files as text. */
  private static final class Pddl {
    static String read(java.nio.file.Path file) {
      try {
        return java.nio.file.Files.readString(file);
      } catch (IOException e) {
        throw new java.io.UncheckedIOException(e);
      }
    }
  }
}
