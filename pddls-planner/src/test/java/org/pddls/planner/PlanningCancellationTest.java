package org.pddls.planner;

import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import org.junit.jupiter.api.AfterAll;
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
  private static final ScheduledExecutorService TIMER = Executors.newSingleThreadScheduledExecutor();

  @AfterAll
  static void stop() {
    TIMER.shutdownNow();
  }

  private static PlanningResult plan(SearchAlgorithm search, int things, AtomicBoolean cancelled) {
    return plan(search, PARSER.parseDomain(Stacking.DOMAIN, "stacking.pddl", ErrorHandler.silent()),
        PARSER.parseProblem(Stacking.problem(things), "stacking.pddl", ErrorHandler.silent()), cancelled);
  }

  private static PlanningResult plan(SearchAlgorithm search, Domain domain, Problem problem, AtomicBoolean cancelled) {
    return PlannerRegistry.find("embedded").orElseThrow().create(PlannerRequest.builder().timeout(LIMIT)
        .search(search).cancelled(cancelled::get).build()).plan(domain, problem);
  }

  private static AtomicBoolean cancelledAfter(long millis) {
    AtomicBoolean cancelled = new AtomicBoolean();
    TIMER.schedule(() -> cancelled.set(true), millis, TimeUnit.MILLISECONDS);
    return cancelled;
  }

  @ParameterizedTest
  @EnumSource(SearchAlgorithm.class)
  void aCancelledSearchStops(SearchAlgorithm search) {
    Domain domain = PARSER.parseDomain(PIGEONHOLE, "pigeonhole.pddl", ErrorHandler.silent());
    Problem problem = PARSER.parseProblem(pigeons(14), "pigeonhole.pddl", ErrorHandler.silent());
    PlanningCancelledException e = assertTimeoutPreemptively(GUARD, () -> assertThrows(
        PlanningCancelledException.class, () -> plan(search, domain, problem, cancelledAfter(500))));
    assertTrue(e.getMessage().contains("cancelled"), e.getMessage());
  }

  /**
   * Pigeons into one hole fewer: relaxed reachability does not prove it unsolvable, and every search runs
   * through the C(27, 13) (about 20 million) states of 14 pigeons far longer than the minute.
   */
  private static final String PIGEONHOLE = "(define (domain pigeonhole) (:requirements :strips :typing)"
      + " (:types pigeon hole) (:predicates (free ?h - hole) (placed ?p - pigeon) (unplaced ?p - pigeon))"
      + " (:action put :parameters (?p - pigeon ?h - hole) :precondition (and (unplaced ?p) (free ?h))"
      + "  :effect (and (placed ?p) (not (unplaced ?p)) (not (free ?h)))))";

  private static String pigeons(int n) {
    StringBuilder objects = new StringBuilder();
    StringBuilder init = new StringBuilder();
    StringBuilder goal = new StringBuilder();
    for (int i = 0; i < n; i++) {
      objects.append(" p").append(i);
      init.append(" (unplaced p").append(i).append(')');
      goal.append(" (placed p").append(i).append(')');
    }
    objects.append(" - pigeon");
    for (int i = 0; i < n - 1; i++) {
      objects.append(" h").append(i);
      init.append(" (free h").append(i).append(')');
    }
    return "(define (problem ph) (:domain pigeonhole) (:objects" + objects + " - hole) (:init" + init
        + ") (:goal (and" + goal + ")))";
  }

  @Test
  void aCancelledGroundingStops() {
    // Grounding 300 things takes far longer than the signal's 200 ms, on any machine.
    PlanningCancelledException e = assertTimeoutPreemptively(GUARD,
        () -> assertThrows(PlanningCancelledException.class,
            () -> plan(SearchAlgorithm.GREEDY, 300, cancelledAfter(200))));
    assertTrue(e.getMessage().contains("grounding"), e.getMessage());
  }

  @Test
  void aSignalThatNeverSaysTrueChangesNothing() {
    assertInstanceOf(PlanningResult.Solved.class, plan(SearchAlgorithm.GREEDY, 6, new AtomicBoolean()));
  }
}
