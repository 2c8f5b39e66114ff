package org.pddls.planner.internal.search;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.pddls.planner.PlannerSettings;
import org.pddls.planner.PlanningResult.NoPlanReason;
import org.pddls.planner.SearchAlgorithm;

/** The memory budget, not a state count, stops a search that the timeout has not stopped yet. */
class MemoryBudgetTest {

  @ParameterizedTest
  @EnumSource(SearchAlgorithm.class)
  void aSearchBeyondItsBudgetStopsWithTheMemoryLimit(SearchAlgorithm algorithm) {
    // After a collection the live heap is far above one kilobyte: the first look at the budget stops it.
    System.gc();
    SearchResult result = Search.run(Tasks.switchesAndFork(24), PlannerSettings.builder().search(algorithm)
        .timeout(Duration.ofSeconds(60)).maxMemory(1024).build());
    SearchResult.Failed failed = assertInstanceOf(SearchResult.Failed.class, result);
    assertEquals(NoPlanReason.MEMORY_LIMIT, failed.reason(), failed.explanation());
    assertTrue(failed.explanation().contains("memory budget"), failed.explanation());
  }

  @ParameterizedTest
  @EnumSource(SearchAlgorithm.class)
  void theDefaultsHaveNoStateLimitAndABudgetBelowTheHeap(SearchAlgorithm algorithm) {
    PlannerSettings settings = PlannerSettings.builder().search(algorithm).build();
    assertEquals(PlannerSettings.UNLIMITED_STATES, settings.maxStates());
    assertTrue(settings.maxMemory() > 0 && settings.maxMemory() < Runtime.getRuntime().maxMemory());
  }
}
