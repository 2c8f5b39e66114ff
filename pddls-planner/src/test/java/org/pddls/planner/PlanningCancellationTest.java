package org.pddls.planner;

import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.BooleanSupplier;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;

/**
 * A cancellation signal stops grounding and every search where the deadline would, and the call throws
 * {@link PlanningCancelledException} instead of answering about the task. The calls' own limits are a
 * minute: only the cancellation can end them within the tests' guard.
 */
class PlanningCancellationTest {

  private static final PddlParser PARSER = PddlParser.create();
  private static final Duration LIMIT = Duration.ofSeconds(60);
  /** Against hangs only: a search that ignored the signal would run the whole minute. */
  private static final Duration GUARD = Duration.ofSeconds(30);

  private static PlanningResult plan(SearchAlgorithm search, int things, BooleanSupplier cancelled) {
    return plan(search, PARSER.parseDomain(Stacking.DOMAIN, "stacking.pddl", ErrorHandler.silent()),
        PARSER.parseProblem(Stacking.problem(things), "stacking.pddl", ErrorHandler.silent()), cancelled);
  }

  private static PlanningResult plan(SearchAlgorithm search, Domain domain, Problem problem,
      BooleanSupplier cancelled) {
    return PlannerRegistry.find("embedded").orElseThrow().create(PlannerRequest.builder().timeout(LIMIT)
        .search(search).cancelled(cancelled).build()).plan(domain, problem);
  }

  /**
   * A signal that says true from its {@code look}-th reading on, as if set between two of them: where the
   * call is when it turns true depends on the readings alone, not on the machine's speed.
   */
  private static BooleanSupplier cancelledAtLook(int look) {
    AtomicInteger looks = new AtomicInteger();
    return () -> looks.incrementAndGet() >= look;
  }

  /** Grounding 14 pigeons never reads the signal; every search reads it thousands of times. */
  @ParameterizedTest
  @EnumSource(SearchAlgorithm.class)
  void aCancelledSearchStops(SearchAlgorithm search) {
    Domain domain = PARSER.parseDomain(Pigeonhole.DOMAIN, "pigeonhole.pddl", ErrorHandler.silent());
    Problem problem = PARSER.parseProblem(Pigeonhole.problem(14), "pigeonhole.pddl", ErrorHandler.silent());
    PlanningCancelledException e = assertTimeoutPreemptively(GUARD, () -> assertThrows(
        PlanningCancelledException.class, () -> plan(search, domain, problem, cancelledAtLook(50))));
    assertTrue(e.getMessage().contains("cancelled during the search"), e.getMessage());
  }

  /**
   * Grounding 300 things reads the signal about a thousand times (with the clock, every so many steps): one
   * that turns true at its 50th reading is set in the middle of the grounding, on a machine of any speed.
   */
  @Test
  void aCancelledGroundingStops() {
    PlanningCancelledException e = assertTimeoutPreemptively(GUARD,
        () -> assertThrows(PlanningCancelledException.class,
            () -> plan(SearchAlgorithm.GREEDY, 300, cancelledAtLook(50))));
    assertTrue(e.getMessage().contains("grounding"), e.getMessage());
  }

  @Test
  void aSignalThatNeverSaysTrueChangesNothing() {
    assertInstanceOf(PlanningResult.Solved.class, plan(SearchAlgorithm.GREEDY, 6, () -> false));
  }
}
