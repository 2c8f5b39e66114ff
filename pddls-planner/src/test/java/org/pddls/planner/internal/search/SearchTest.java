package org.pddls.planner.internal.search;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.Arrays;
import java.util.function.Supplier;
import java.util.stream.Stream;
import org.junit.jupiter.api.Named;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.MethodSource;
import org.pddls.planner.PlannerSettings;
import org.pddls.planner.PlanningResult.NoPlanReason;
import org.pddls.planner.SearchAlgorithm;
import org.pddls.planner.internal.task.GroundTask;

class SearchTest {

  private static SearchResult run(GroundTask task, SearchAlgorithm algorithm) {
    return Search.run(task, PlannerSettings.builder().search(algorithm).timeout(Duration.ofSeconds(20)).build());
  }

  private static SearchResult.Found solve(GroundTask task, SearchAlgorithm algorithm) {
    SearchResult result = run(task, algorithm);
    SearchResult.Found found = assertInstanceOf(SearchResult.Found.class, result, () -> result.toString());
    double cost = Simulator.check(task, found.actions());
    assertEquals(cost, found.cost(), 1e-9, "reported cost is the plan's cost");
    return found;
  }

  /** Solvable tasks with their optimal cost. */
  static Stream<Arguments> solvable() {
    return Stream.of(
        task("blocks, tower of 3 reversed", () -> Tasks.reverseTower(3), 6),
        task("blocks, tower of 6 reversed", () -> Tasks.reverseTower(6), 12),
        task("roads with action costs and a zero-cost toggle", Tasks::roads, 6),
        task("briefcase (conditional effects, negative precondition)", Tasks::briefcase, 7),
        task("delete then add", Tasks::deleteThenAdd, 1),
        task("zero-cost cycles", Tasks::freeCycle, 0),
        task("counter to 8 (numeric goal)", Tasks::counterToEight, 4),
        task("undefined values make actions inapplicable", Tasks::undefinedShortcut, 16));
  }

  private static Arguments task(String name, Supplier<GroundTask> task, double optimum) {
    return Arguments.of(Named.of(name, task), optimum);
  }

  static Stream<Arguments> everyAlgorithmOnEverySolvableTask() {
    return solvable().flatMap(args -> Arrays.stream(SearchAlgorithm.values())
        .map(algorithm -> Arguments.of(args.get()[0], args.get()[1], algorithm)));
  }

  @ParameterizedTest(name = "{2}: {0}")
  @MethodSource("everyAlgorithmOnEverySolvableTask")
  void findsValidPlans(Supplier<GroundTask> task, double optimum, SearchAlgorithm algorithm) {
    SearchResult.Found found = solve(task.get(), algorithm);
    assertTrue(found.cost() >= optimum - 1e-9, "no plan beats the optimum");
  }

  @ParameterizedTest(name = "{0}")
  @MethodSource("solvable")
  void astarIsOptimal(Supplier<GroundTask> task, double optimum) {
    assertEquals(optimum, solve(task.get(), SearchAlgorithm.ASTAR).cost(), 1e-9);
  }

  @Test
  void greedyStaysCloseOnBlocks() {
    // h_FF with helpful actions is not optimal but should not wander on a small tower.
    assertTrue(solve(Tasks.reverseTower(8), SearchAlgorithm.GREEDY).actions().length <= 24);
  }

  @Test
  void emptyPlanWhenTheGoalHoldsInitially() {
    GroundTask task = new TaskBuilder().init("(p)").goal("(p)").build();
    assertEquals(0, solve(task, SearchAlgorithm.GREEDY).actions().length);
  }

  static Stream<Arguments> unsolvable() {
    return Stream.of(
            Named.<Supplier<GroundTask>>of("goal without achiever", Tasks::noAchiever),
            Named.<Supplier<GroundTask>>of("relaxed reachable, really not", Tasks::forkInTheRoad),
            Named.<Supplier<GroundTask>>of("4096 states, then not", () -> Tasks.switchesAndFork(12)))
        .flatMap(t -> Arrays.stream(SearchAlgorithm.values()).map(a -> Arguments.of(t, a)));
  }

  @ParameterizedTest(name = "{1}: {0}")
  @MethodSource("unsolvable")
  void provesUnsolvability(Supplier<GroundTask> task, SearchAlgorithm algorithm) {
    SearchResult.Failed failed = assertInstanceOf(SearchResult.Failed.class, run(task.get(), algorithm));
    assertEquals(NoPlanReason.UNSOLVABLE, failed.reason(), failed.explanation());
  }

  @Test
  void exhaustingTheSwitchesVisitsEveryState() {
    // 2^12 switch settings times {p, q, r}: each evaluated once; with q or r the other is out of
    // reach even ignoring deletes, so only the 4096 states with p are expanded.
    SearchResult.Failed failed = assertInstanceOf(SearchResult.Failed.class,
        run(Tasks.switchesAndFork(12), SearchAlgorithm.ASTAR));
    assertEquals(4096, failed.expanded());
    assertEquals(3 * 4096, failed.evaluated());
  }

  @ParameterizedTest
  @EnumSource(SearchAlgorithm.class)
  void stopsAtTheStateLimit(SearchAlgorithm algorithm) {
    SearchResult result = Search.run(Tasks.switchesAndFork(20),
        PlannerSettings.builder().search(algorithm).maxStates(1000).build());
    SearchResult.Failed failed = assertInstanceOf(SearchResult.Failed.class, result);
    assertEquals(NoPlanReason.MEMORY_LIMIT, failed.reason());
    assertTrue(failed.expanded() <= 1001);
  }

  @ParameterizedTest
  @EnumSource(SearchAlgorithm.class)
  void stopsAtTheTimeLimit(SearchAlgorithm algorithm) {
    long start = System.nanoTime();
    SearchResult result = Search.run(Tasks.switchesAndFork(30),
        PlannerSettings.builder().search(algorithm).timeout(Duration.ofMillis(200)).build());
    SearchResult.Failed failed = assertInstanceOf(SearchResult.Failed.class, result);
    assertEquals(NoPlanReason.TIME_LIMIT, failed.reason());
    // Generous for a loaded machine: the 2^30 switch settings would take far longer to search.
    assertTrue(System.nanoTime() - start < 20_000_000_000L, "stops soon after the limit");
  }

  @ParameterizedTest
  @EnumSource(SearchAlgorithm.class)
  void samePlanEveryTime(SearchAlgorithm algorithm) {
    int[] first = solve(Tasks.reverseTower(7), algorithm).actions();
    int[] second = solve(Tasks.reverseTower(7), algorithm).actions();
    assertArrayEquals(first, second);
  }

  @Test
  void briefcaseMovesOnlyWhatIsInside() {
    GroundTask task = Tasks.briefcase();
    int[] plan = solve(task, SearchAlgorithm.ASTAR).actions();
    long moves = Arrays.stream(plan).filter(a -> task.actions().get(a).name().equals("move")).count();
    assertEquals(3, moves, "l1 to l2 to l3 and back: the objects ride along only inside");
  }

  @ParameterizedTest(name = "anytime after {0}: {1}")
  @MethodSource("greedyOnEverySolvableTask")
  void anytimeSearchImprovesItsFirstPlanToTheOptimumGivenTime(SearchAlgorithm first, Supplier<GroundTask> task,
      double optimum) {
    GroundTask ground = task.get();
    java.util.List<Double> costs = new java.util.ArrayList<>();
    SearchResult result = Search.run(ground, PlannerSettings.builder().search(first).anytime(true)
        .timeout(Duration.ofSeconds(20)).build(), org.pddls.planner.internal.Deadline.after(Duration.ofSeconds(20)),
        better -> costs.add(Simulator.check(ground, better.actions())));
    SearchResult.Found found = assertInstanceOf(SearchResult.Found.class, result, () -> result.toString());
    assertEquals(optimum, found.cost(), 1e-9, "the last search proves no cheaper plan exists");
    assertEquals(found.cost(), costs.get(costs.size() - 1), 1e-9, "the answer is the last plan handed out");
    for (int i = 1; i < costs.size(); i++) {
      assertTrue(costs.get(i) < costs.get(i - 1), () -> "each plan handed out is better: " + costs);
    }
  }

  static Stream<Arguments> greedyOnEverySolvableTask() {
    return Stream.of(SearchAlgorithm.GREEDY, SearchAlgorithm.LAMA).flatMap(algorithm -> solvable()
        .map(args -> Arguments.of(algorithm, args.get()[0], args.get()[1])));
  }

  @Test
  void anytimeRoadsFindTheCheapPlanAfterTheShortOne() {
    GroundTask ground = Tasks.roads();
    java.util.List<Double> costs = new java.util.ArrayList<>();
    Search.run(ground, PlannerSettings.builder().anytime(true).build(),
        org.pddls.planner.internal.Deadline.after(Duration.ofSeconds(20)), better -> costs.add(better.cost()));
    assertEquals(java.util.List.of(11.0, 6.0), costs, "greedy counts steps (s-a-t), weighted A* costs");
  }
}
