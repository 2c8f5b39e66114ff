package org.pddls.planner.internal.ground;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Domain;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.Problem;
import org.pddls.planner.internal.task.GroundTask;

/**
 * IBM's demo2: {@code increase} and a numeric goal (as many pillars inserted as there are to insert).
 * With its own data no {@code insertable} fact holds, so the goal is relaxed-unreachable; with the
 * resolver's facts (every pillar fits some hole, SquarePillar_3 not SquareHole_6) it is not.
 */
class Demo2GroundingTest {

  static final Path DEMO2 = Path.of(System.getProperty("pddls.peer", "../../shared/peer/ibm-pddls-demo2"));
  static final String GOAL = "(= (number-of-pillars-inserted) (number-of-pillars-to-insert))";

  Domain domain;
  Problem problem;

  @BeforeEach
  void parse() {
    Path d = DEMO2.resolve("demo2_domain.pddls");
    Assumptions.assumeTrue(Files.isRegularFile(d), "IBM's demo2 is not at " + DEMO2 + "; skipping");
    domain = Pddl.domain(d);
    problem = Pddl.problem(DEMO2.resolve("demo2_problem.pddls"));
  }

  @Test
  void withItsOwnDataTheNumericGoalIsNamedUnreachable() {
    Grounding g = Grounder.ground(domain, problem);
    assertEquals(List.of(GOAL), g.unreachableGoals());
    assertEquals(List.of(), g.task().actions(), "nothing is insertable, so no action is reachable");
  }

  @Test
  void withTheResolvedFactsItGroundsWithIncreaseAndANumericGoal() {
    Grounding g = Grounder.ground(domain, withInsertable(
        "CylindricalPillar_1 CylindricalHole_4", "TriangularPillar_2 TriangularHole_5",
        "TriangularPillar_2 CylindricalHole_4", "SquarePillar_3 CylindricalHole_4"));
    GroundTask t = g.task();
    assertEquals(List.of(), g.unreachableGoals());
    assertEquals(List.of("(number-of-pillars-inserted)"), t.numericVariables());
    assertEquals(4, t.actions().size());
    assertTrue(TaskText.actions(t).contains("pick-n-insert SquarePillar_3 CylindricalHole_4:"
        + " (clear CylindricalHole_4) (available SquarePillar_3) ->"
        + " -(clear CylindricalHole_4) -(available SquarePillar_3)"
        + " increase (number-of-pillars-inserted) 1"), TaskText.actions(t).toString());
    assertEquals(" (= (number-of-pillars-inserted) 3)", TaskText.condition(t, t.goal()));
  }

  @Test
  void aGoalOnTheSquarePillarInTheSquareHoleNamesThatLiteral() {
    Problem p = withInsertable("SquarePillar_3 CylindricalHole_4").toBuilder()
        .goal(Pddl.problem("(define (problem q) (:domain planners-demo2) (:objects SquarePillar_3 - pillar"
            + " SquareHole_6 - hole) (:goal (and (not (clear SquareHole_6)) (not (available SquarePillar_3)))))").goal())
        .build();
    Grounding g = Grounder.ground(domain, p);
    assertEquals(List.of("(not (clear SquareHole_6))"), g.unreachableGoals());
  }

  private Problem withInsertable(String... pairs) {
    List<InitElement> init = new ArrayList<>(problem.init());
    for (String pair : pairs) {
      String[] po = pair.split(" ");
      init.add(Atom.of("insertable", po[0], po[1]));
    }
    return problem.toBuilder().init(init).build();
  }
}
