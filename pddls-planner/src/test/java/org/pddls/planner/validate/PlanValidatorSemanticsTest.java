package org.pddls.planner.validate;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * One line per case: a plan on one of the inline {@link Domains} and the exact report the validator must
 * give, which pins the verdict, the failing step, the kind and the false literals at once.
 */
class PlanValidatorSemanticsTest {

  static final Map<String, InlineTask> TASKS = Map.of(
      "blocks", Domains.BLOCKS, "lights", Domains.LIGHTS, "trucks", Domains.TRUCKS, "reach", Domains.REACH);

  static Stream<Arguments> cases() {
    return Stream.of(
        // typing, hierarchy, constants, equality, negative preconditions; delete before add
        row("blocks", "(pickup c a) (putdown c table) (pickup a table) (putdown a b)", "plan valid (4 steps, cost 4)"),
        row("blocks", "(pickup c a) (putdown c table) (pickup a table) (putdown a b) (pickup c table) (putdown c table)",
            "plan valid (6 steps, cost 6)"),
        row("blocks", "(PICKUP C A) (putdown c TABLE) (Pickup a table) (putdown a b)", "plan valid (4 steps, cost 4)"),
        row("blocks", "(pickup a table)", "step 1 (pickup a table): precondition not satisfied: (clear a) is false"),
        row("blocks", "(pickup c a) (pickup b table)",
            "step 2 (pickup b table): precondition not satisfied: (handempty) is false"),
        row("blocks", "(pickup c c)",
            "step 1 (pickup c c): precondition not satisfied: (on c c), (not (= c c)) are false"),
        row("blocks", "(fly a)", "step 1 (fly a): unknown action: the domain has no action 'fly'"),
        row("blocks", "(pickup c)", "step 1 (pickup c): wrong number of arguments: 'pickup' takes 2 arguments, the step gives 1"),
        row("blocks", "(pickup c d)",
            "step 1 (pickup c d): unknown object: 'd' is neither an object of the problem nor a constant of the domain"),
        row("blocks", "(pickup table c)",
            "step 1 (pickup table c): argument of the wrong type: 'table' is not of type block (parameter ?x)"),
        row("blocks", "(pickup c a)", "the plan ends without reaching the goal: (on a b) is false"),
        row("blocks", "", "the plan ends without reaching the goal: (on a b) is false"),
        // ADL: or, imply, exists, forall; forall/when effects read the state before; either
        row("lights", "(toggle-room r1) (move r1 r2) (move r2 r3)", "plan valid (3 steps, cost 3)"),
        row("lights", "(inspect s1) (inspect l1) (toggle-room r1) (move r1 r2) (move r2 r3)", "plan valid (5 steps, cost 5)"),
        row("lights", "(inspect r1)",
            "step 1 (inspect r1): argument of the wrong type: 'r1' is not of type lamp or switch (parameter ?x)"),
        row("lights", "(toggle-room r1) (leave-lit r1)", "step 2 (leave-lit r1): precondition not satisfied: "
            + "(forall (?l - lamp) (imply (in ?l r1) (on ?l))) is false"),
        row("lights", "(move r1 r3)",
            "step 1 (move r1 r3): precondition not satisfied: (or (connected r1 r3) (connected r3 r1)) is false"),
        row("lights", "(move r1 r2) (leave-lit r2)",
            "step 2 (leave-lit r2): precondition not satisfied: (exists (?l - lamp) (in ?l r2)) is false"),
        row("lights", "(move r1 r2) (move r2 r3)",
            "the plan ends without reaching the goal: (on l2), (not (on l1)) are false"),
        row("lights", "(toggle-room r1) (toggle-room r1) (move r1 r2) (move r2 r3)",
            "the plan ends without reaching the goal: (on l2), (not (on l1)) are false"),
        row("lights", "(move r1 r2) (move r2 r1)",
            "the plan ends without reaching the goal: (forall (?r - room) (visited ?r)), (on l2), (not (on l1)) are false"),
        // numeric fluents, simultaneous updates, action costs, metric
        row("trucks", "(drive t1 p1 p2) (refuel t1) (drive t1 p2 p3) (double)", "plan valid (4 steps, cost 8, metric 23)"),
        row("trucks", "(drive t1 p1 p2) (drive t1 p2 p3)", "step 2 (drive t1 p2 p3): precondition not satisfied: "
            + "(>= (fuel t1) (distance p2 p3)) is false ((fuel t1) = 2, (distance p2 p3) = 4)"),
        row("trucks", "(refuel t1) (refuel t1)", "step 2 (refuel t1): precondition not satisfied: "
            + "(< (fuel t1) (capacity t1)) is false ((fuel t1) = 10, (capacity t1) = 10)"),
        row("trucks", "(divide)", "step 1 (divide): arithmetic error: division by zero in (/ (weight) (loads))"),
        row("trucks", "(conflict)", "step 1 (conflict): conflicting effects: (weight) is assigned both 1 and 2"),
        row("trucks", "(mystery)", "step 1 (mystery): undefined value: (unset) has no value"),
        row("trucks", "(spoil)", "step 1 (spoil): undefined value: (unset) has no value to increase"),
        row("trucks", "(drive t1 p1 p2) (refuel t1) (drive t1 p2 p3) (double) (halve)",
            "the plan ends without reaching the goal: (= (weight) (* 2 1.5)) is false ((weight) = 1.5)"),
        row("trucks", "(drive t1 p1 p2) (refuel t1) (drive t1 p2 p3)", "the plan ends without reaching the goal: "
            + "(>= (loads) 1.5), (= (weight) (* 2 1.5)) are false ((loads) = 0, (weight) = 1.5)"),
        // derived predicates: recursion, negation of a lower stratum, recomputed after every step
        row("reach", "(mark n1 n3)", "plan valid (1 step, cost 1)"),
        row("reach", "(cut n2 n3) (mark n1 n3)", "step 2 (mark n1 n3): precondition not satisfied: (reach n1 n3) is false"),
        row("reach", "(mark n1 n4)", "step 1 (mark n1 n4): precondition not satisfied: (free n4) is false"),
        row("reach", "(celebrate n3)", "step 1 (celebrate n3): precondition not satisfied: (isolated n3) is false"),
        row("reach", "(cut n3 n4) (celebrate n3)", "plan valid (2 steps, cost 2)"));
  }

  private static Arguments row(String task, String plan, String report) {
    return Arguments.of(task, plan, report);
  }

  @ParameterizedTest(name = "{0}: {1}")
  @MethodSource("cases")
  void reportsAsExpected(String task, String plan, String expected) {
    ValidationReport report = TASKS.get(task).validate(plan);
    assertEquals(expected, report.describe());
    assertEquals(expected.startsWith("plan valid"), report.valid());
  }
}
