package org.pddls.planner;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanStep;
import org.pddls.planner.validate.PlanValidator;

/** The embedded planner through its public API: what it answers, and that its answers can be trusted. */
class EmbeddedPlannerTest {

  private static final String ROADS = """
      (define (domain roads)
        (:requirements :typing :action-costs)
        (:types place)
        (:predicates (at ?p - place) (road ?a ?b - place))
        (:functions (length ?a ?b - place) (total-cost))
        (:action drive :parameters (?a ?b - place)
          :precondition (and (at ?a) (road ?a ?b))
          :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (length ?a ?b)))))
      """;

  /** Direct road a→d costs 10; the detour a→b→c→d costs 3: greedy may drive straight, A* must not. */
  private static final String DETOUR = """
      (define (problem detour) (:domain roads)
        (:objects a b c d - place)
        (:init (at a) (road a d) (road a b) (road b c) (road c d)
          (= (length a d) 10) (= (length a b) 1) (= (length b c) 1) (= (length c d) 1) (= (total-cost) 0))
        (:goal (at d))
        (:metric minimize (total-cost)))
      """;

  private static final String PEGS = """
      (define (domain pegs)
        (:requirements :typing :numeric-fluents)
        (:types pillar hole)
        (:predicates (available ?o - (either pillar hole)) (insertable ?p - pillar ?h - hole))
        (:functions (inserted))
        (:action insert :parameters (?p - pillar ?h - hole)
          :precondition (and (available ?p) (available ?h) (insertable ?p ?h))
          :effect (and (not (available ?p)) (not (available ?h)) (increase (inserted) 1))))
      """;

  /** As IBM's demo2 after resolution: the square pillar fits no hole, so three can never be inserted. */
  private static final String PEGS_STUCK = """
      (define (problem stuck) (:domain pegs)
        (:objects Round_1 Square_3 - pillar RoundHole_4 TriHole_6 - hole)
        (:init (available Round_1) (available Square_3) (available RoundHole_4) (available TriHole_6)
          (insertable Round_1 RoundHole_4) (insertable Round_1 TriHole_6) (= (inserted) 0))
        (:goal (= (inserted) 2)))
      """;

  private static Domain domain(String text) {
    return PddlParser.create().parseDomain(text, "domain.pddl", new DiagnosticCollector(ErrorHandler.silent()));
  }

  private static Problem problem(String text) {
    return PddlParser.create().parseProblem(text, "problem.pddl", new DiagnosticCollector(ErrorHandler.silent()));
  }

  private static Plan solve(EmbeddedPlanner planner, String domain, String problem) {
    PlanningResult result = planner.plan(domain(domain), problem(problem));
    return assertInstanceOf(PlanningResult.Solved.class, result, result::toString).plan();
  }

  @Test
  void optimalSearchTakesTheCheapDetour() {
    EmbeddedPlanner astar = EmbeddedPlanner.create(PlannerSettings.builder().search(SearchAlgorithm.ASTAR).build());
    Plan plan = solve(astar, ROADS, DETOUR);
    assertEquals(List.of(PlanStep.of("drive", "a", "b"), PlanStep.of("drive", "b", "c"),
        PlanStep.of("drive", "c", "d")), plan.steps());
    assertEquals(3.0, plan.cost().getAsDouble());
  }

  @Test
  void everySearchReturnsAPlanTheValidatorAccepts() {
    for (SearchAlgorithm search : SearchAlgorithm.values()) {
      EmbeddedPlanner planner = EmbeddedPlanner.create(PlannerSettings.builder().search(search).build());
      Plan plan = solve(planner, ROADS, DETOUR);
      assertTrue(PlanValidator.create().validate(domain(ROADS), problem(DETOUR), plan).valid(), search::name);
      assertTrue(plan.cost().getAsDouble() >= 3.0, search::name);
    }
  }

  @Test
  void aGoalNoActionReachesIsNamed() {
    String problem = DETOUR.replace("(:goal (at d))", "(:goal (and (at d) (road d a)))");
    PlanningResult result = EmbeddedPlanner.create().plan(domain(ROADS), problem(problem));
    PlanningResult.NoPlan none = assertInstanceOf(PlanningResult.NoPlan.class, result);
    assertEquals(PlanningResult.NoPlanReason.UNSOLVABLE, none.reason());
    assertEquals(List.of("(road d a)"), none.unreachableGoals());
  }

  @Test
  void anExhaustedSearchNamesTheObjectsNoActionUses() {
    PlanningResult result = EmbeddedPlanner.create().plan(domain(PEGS), problem(PEGS_STUCK));
    PlanningResult.NoPlan none = assertInstanceOf(PlanningResult.NoPlan.class, result);
    assertEquals(PlanningResult.NoPlanReason.UNSOLVABLE, none.reason());
    assertTrue(none.explanation().contains("no reachable action involves Square_3"), none.explanation());
  }

  @Test
  void numericGoalsArePlanned() {
    Plan plan = solve(EmbeddedPlanner.create(), PEGS, PEGS_STUCK.replace("(= (inserted) 2)", "(= (inserted) 1)"));
    assertEquals(1, plan.length());
  }

  @Test
  void theStateLimitIsReportedAsMemory() {
    EmbeddedPlanner tiny = EmbeddedPlanner.create(PlannerSettings.builder().maxStates(2).build());
    PlanningResult result = tiny.plan(domain(ROADS), problem(DETOUR.replace("(road a d)", "")));
    assertEquals(PlanningResult.NoPlanReason.MEMORY_LIMIT, assertInstanceOf(PlanningResult.NoPlan.class, result).reason());
  }

  @Test
  void derivedPredicatesArePlannedNotIgnored() {
    // Roads are one-way in the problem; the rule makes each one both ways: d reaches a only through it.
    String derived = ROADS.replace("(:action drive", "(:derived (link ?a ?b - place) (or (road ?a ?b) (road ?b ?a)))\n  (:action drive")
        .replace("(road ?a ?b - place))", "(road ?a ?b - place) (link ?a ?b - place))")
        .replace(":precondition (and (at ?a) (road ?a ?b))", ":precondition (and (at ?a) (link ?a ?b))")
        .replace(":effect (and (not (at ?a)) (at ?b) (increase (total-cost) (length ?a ?b)))", ":effect (and (not (at ?a)) (at ?b) (increase (total-cost) 1))")
        .replace(":action-costs", ":action-costs :derived-predicates :disjunctive-preconditions");
    Plan plan = solve(EmbeddedPlanner.create(PlannerSettings.builder().search(SearchAlgorithm.ASTAR).build()), derived,
        DETOUR.replace("(at a)", "(at d)").replace("(:goal (at d))", "(:goal (at a))"));
    assertEquals(List.of(PlanStep.of("drive", "d", "a")), plan.steps());
  }

  @Test
  void statisticsDescribeTheRun() {
    PlanningResult result = EmbeddedPlanner.create(PlannerSettings.builder().timeout(Duration.ofSeconds(5)).build())
        .plan(domain(ROADS), problem(DETOUR));
    PlanningStatistics stats = result.statistics();
    assertEquals(4, stats.groundActions());
    assertTrue(stats.facts() >= 4 && stats.expanded() >= 1, stats::toString);
  }
}
