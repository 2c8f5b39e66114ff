package org.pddls.planner;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.parser.PddlParser;

/** The embedded planner's timeout is one deadline for grounding and search together. */
class PlanningDeadlineTest {

  private static final PddlParser PARSER = PddlParser.create();

  private static PlanningResult plan(int things, Duration timeout) {
    return EmbeddedPlanner.create(PlannerSettings.builder().timeout(timeout).build()).plan(
        PARSER.parseDomain(Stacking.DOMAIN, "stacking.pddl", ErrorHandler.silent()),
        PARSER.parseProblem(Stacking.problem(things), "stacking.pddl", ErrorHandler.silent()));
  }

  @Test
  void aTinyDeadlineStopsGroundingWithTheTimeLimit() {
    long start = System.nanoTime();
    PlanningResult.NoPlan none = assertInstanceOf(PlanningResult.NoPlan.class, plan(300, Duration.ofMillis(50)));
    Duration took = Duration.ofNanos(System.nanoTime() - start);
    assertEquals(PlanningResult.NoPlanReason.TIME_LIMIT, none.reason(), none.explanation());
    assertTrue(none.explanation().contains("while grounding"), none.explanation());
    // Generous: grounding this task whole takes many times longer on a loaded machine.
    assertTrue(took.compareTo(Duration.ofSeconds(20)) < 0, "answered after " + took);
  }

  @Test
  void aDeadlinePassedInTheSearchIsTheTimeLimitToo() {
    // 14 pigeons ground at once, and no search goes through their millions of states in the limit.
    PlanningResult result = EmbeddedPlanner.create(PlannerSettings.builder().timeout(Duration.ofSeconds(3)).build())
        .plan(PARSER.parseDomain(Pigeonhole.DOMAIN, "pigeonhole.pddl", ErrorHandler.silent()),
            PARSER.parseProblem(Pigeonhole.problem(14), "pigeonhole.pddl", ErrorHandler.silent()));
    PlanningResult.NoPlan none = assertInstanceOf(PlanningResult.NoPlan.class, result);
    assertEquals(PlanningResult.NoPlanReason.TIME_LIMIT, none.reason(), none.explanation());
    assertTrue(none.statistics().expanded() > 0 && !none.explanation().contains("while grounding"),
        none.explanation());
  }

  @Test
  void aSmallStackingTaskIsStillSolved() {
    assertInstanceOf(PlanningResult.Solved.class, plan(6, Duration.ofSeconds(30)));
  }
}
