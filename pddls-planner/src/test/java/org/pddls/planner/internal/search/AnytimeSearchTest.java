package org.pddls.planner.internal.search;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;
import java.util.stream.Stream;
import org.junit.jupiter.api.Named;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.pddls.planner.PlannerSettings;
import org.pddls.planner.PlanningResult.NoPlanReason;
import org.pddls.planner.internal.Deadline;
import org.pddls.planner.internal.task.GroundTask;

class AnytimeSearchTest {

  private static final double UNBOUNDED = Double.POSITIVE_INFINITY;

  private static SearchResult lazy(GroundTask ground, double weight, double bound) {
    CompiledTask task = new CompiledTask(ground);
    RelaxedTask relaxed = new RelaxedTask(task);
    SearchSpace space = new SearchSpace(task, Deadline.after(Duration.ofSeconds(20)), Long.MAX_VALUE, Long.MAX_VALUE);
    LandmarkGraph graph = LandmarkGraph.build(relaxed, task.initialWords, Deadline.none());
    return new LamaSearch(space, new FfHeuristic(relaxed, CostType.PLUS_ONE),
        new LandmarkCountHeuristic(relaxed, graph, CostType.PLUS_ONE), weight, bound).run();
  }

  static Stream<Arguments> weights() {
    return Stream.of(5.0, 1.0, UNBOUNDED).map(w -> Arguments.of(Named.of(w == UNBOUNDED ? "greedy" : "w=" + w, w)));
  }

  @ParameterizedTest(name = "{0}")
  @MethodSource("weights")
  void theBoundPrunesEveryPlanThatCostsAsMuch(double weight) {
    // Blocks, a tower of 4 reversed: no plan costs less than 8.
    SearchResult pruned = lazy(Tasks.reverseTower(4), weight, 8);
    SearchResult.Failed failed = assertInstanceOf(SearchResult.Failed.class, pruned, pruned::toString);
    assertEquals(NoPlanReason.UNSOLVABLE, failed.reason());
    SearchResult.Found found = assertInstanceOf(SearchResult.Found.class, lazy(Tasks.reverseTower(4), weight, 9));
    assertEquals(8, found.cost(), 1e-9, "only the optimum costs less than 9");
    assertEquals(8, Simulator.check(Tasks.reverseTower(4), found.actions()), 1e-9);
  }

  @Test
  void weightedSearchWeighsPathCostsWhereGreedyCountsSteps() {
    // Roads: s-a-t costs 11 in two steps, s-b-c-t 6 in three.
    SearchResult.Found found = assertInstanceOf(SearchResult.Found.class, lazy(Tasks.roads(), 1, UNBOUNDED));
    assertEquals(6, found.cost(), 1e-9);
    assertEquals(6, Simulator.check(Tasks.roads(), found.actions()), 1e-9);
  }

  static Stream<Arguments> unitCostTasks() {
    return Stream.of(
        Arguments.of(Named.<Supplier<GroundTask>>of("blocks, tower of 6 reversed", () -> Tasks.reverseTower(6))),
        Arguments.of(Named.<Supplier<GroundTask>>of("briefcase", Tasks::briefcase)));
  }

  @ParameterizedTest(name = "{0}")
  @MethodSource("unitCostTasks")
  void eachPlanHandedOutIsValidAndNoLongerThanTheOneBefore(Supplier<GroundTask> task) {
    GroundTask ground = task.get();
    List<int[]> plans = new ArrayList<>();
    SearchResult result = Search.run(ground, PlannerSettings.builder().anytime(true).build(),
        Deadline.after(Duration.ofSeconds(20)), better -> plans.add(better.actions()));
    SearchResult.Found found = assertInstanceOf(SearchResult.Found.class, result);
    assertFalse(plans.isEmpty());
    for (int i = 0; i < plans.size(); i++) {
      assertEquals(plans.get(i).length, Simulator.check(ground, plans.get(i)), 1e-9, "valid, one per step");
      if (i > 0) {
        assertTrue(plans.get(i).length < plans.get(i - 1).length, "shorter than the plan before");
      }
    }
    assertEquals(plans.get(plans.size() - 1).length, found.actions().length, "the answer is the last plan");
  }

  @Test
  void underPlusOneALandmarkCountsItsCheapestAchiever() {
    // (at t) is the only landmark not true at first; its achievers are drive s-t (4) and u-t (7).
    TaskBuilder t = new TaskBuilder().init("(at s)").goal("(at t)");
    t.action("drive", "s", "t").pre("(at s)").add("(at t)").del("(at s)").cost(4).done();
    t.action("drive", "s", "u").pre("(at s)").add("(at u)").del("(at s)").cost(1).done();
    t.action("drive", "u", "t").pre("(at u)").add("(at t)").del("(at u)").cost(7).done();
    CompiledTask task = new CompiledTask(t.build());
    RelaxedTask relaxed = new RelaxedTask(task);
    LandmarkGraph graph = LandmarkGraph.build(relaxed, task.initialWords, Deadline.none());
    double one = new LandmarkCountHeuristic(relaxed, graph).evaluate(task.initialWords.clone(), null);
    double plusOne = new LandmarkCountHeuristic(relaxed, graph, CostType.PLUS_ONE)
        .evaluate(task.initialWords.clone(), null);
    assertEquals(1, one);
    assertEquals(5, plusOne, "cost 4 + 1");
  }
}
