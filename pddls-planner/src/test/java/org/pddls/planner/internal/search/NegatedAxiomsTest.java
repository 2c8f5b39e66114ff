package org.pddls.planner.internal.search;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.pddls.planner.internal.task.Condition;
import org.pddls.planner.internal.task.GroundAxiom;

/** The rules that reach "not d" in the relaxation, as Fast Downward's approximate_negative_cycles. */
class NegatedAxiomsTest {

  private static GroundAxiom axiom(int head, int[] positive, int[] negative, int layer) {
    return new GroundAxiom(head, new Condition(positive, negative, List.of()), layer);
  }

  @Test
  void anAcyclicDerivedFactIsFalseWhenEachOfItsAxiomsHasAFalseLiteral() {
    // facts 0..2 of the task; d = 3 <- 0 and not 1; d <- 2.
    NegatedAxioms rules = new NegatedAxioms(List.of(
        axiom(3, new int[] {0}, new int[] {1}, 0),
        axiom(3, new int[] {2}, new int[0], 0)), 4);
    List<NegatedAxioms.Clause> clauses = rules.clauses(3);
    assertEquals(2, clauses.size());
    // not d <- not 0 and not 2;  not d <- 1 and not 2.
    assertArrayEquals(new int[0], clauses.get(0).positive());
    assertArrayEquals(new int[] {0, 2}, clauses.get(0).negative());
    assertArrayEquals(new int[] {1}, clauses.get(1).positive());
    assertArrayEquals(new int[] {2}, clauses.get(1).negative());
    assertArrayEquals(new int[] {0, 2}, rules.negatedIn(3));
    assertTrue(rules.clauses(0).isEmpty(), "a task fact's negation is reached by deletes only");
  }

  @Test
  void aDerivedFactOnACycleIsFreeToNegate() {
    // 2 <- 0 and 3;  3 <- 1 and 2: 2 and 3 depend on each other.
    NegatedAxioms rules = new NegatedAxioms(List.of(
        axiom(2, new int[] {0, 3}, new int[0], 0),
        axiom(3, new int[] {1, 2}, new int[0], 0)), 4);
    for (int d : new int[] {2, 3}) {
      assertEquals(1, rules.clauses(d).size());
      assertEquals(0, rules.clauses(d).get(0).positive().length + rules.clauses(d).get(0).negative().length);
    }
  }

  @Test
  void aDerivedFactWithATrueBodyCannotBeNegated() {
    NegatedAxioms rules = new NegatedAxioms(List.of(axiom(1, new int[0], new int[0], 0),
        axiom(1, new int[] {0}, new int[0], 0)), 2);
    assertTrue(rules.clauses(1).isEmpty());
  }
}
