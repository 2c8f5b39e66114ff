package org.pddls.planner.internal.search;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import org.pddls.planner.internal.Deadline;
import org.pddls.planner.internal.task.GroundTask;

class ActionEliminationTest {

  /** s, a and t in a line, and a horn that toggles a flag at no cost; the goal is to be at t. */
  private static GroundTask line() {
    TaskBuilder t = new TaskBuilder().init("(at s)", "(quiet)").goal("(at t)");
    move(t, "s", "a", 1); // 0
    move(t, "a", "s", 1); // 1
    move(t, "a", "t", 1); // 2
    move(t, "s", "t", 5); // 3
    t.action("honk").pre("(quiet)").add("(loud)").del("(quiet)").cost(0).done(); // 4
    t.action("hush").pre("(loud)").add("(quiet)").del("(loud)").cost(0).done(); // 5
    return t.build();
  }

  private static void move(TaskBuilder t, String from, String to, double cost) {
    t.action("drive", from, to).pre("(at " + from + ")").add("(at " + to + ")").del("(at " + from + ")")
        .cost(cost).done();
  }

  private static int[] shorten(GroundTask task, int... plan) {
    int[] shorter = new ActionElimination(new CompiledTask(task)).shorten(plan, Deadline.none());
    Simulator.check(task, shorter); // throws when the plan does not reach the goal
    return shorter;
  }

  @Test
  void aStepAndTheStepThatUndoesItGoTogether() {
    // s-a, a-s, s-a, a-t: the first two are a detour; dropping s-a leaves a-s inapplicable, so it goes too.
    assertArrayEquals(new int[] {0, 2}, shorten(line(), 0, 1, 0, 2));
  }

  @Test
  void aFreeStepThatServesNoGoalIsDroppedToo() {
    assertArrayEquals(new int[] {0, 2}, shorten(line(), 4, 0, 5, 2));
  }

  @Test
  void aPlanWithoutRedundantStepsIsKept() {
    assertArrayEquals(new int[] {0, 2}, shorten(line(), 0, 2));
    assertArrayEquals(new int[] {3}, shorten(line(), 3));
  }

  @Test
  void theCostIsTheCostOfTheStepsFromTheInitialState() {
    ActionElimination elimination = new ActionElimination(new CompiledTask(line()));
    assertEquals(7, elimination.cost(new int[] {0, 1, 3}), 1e-9);
    assertEquals(Double.POSITIVE_INFINITY, elimination.cost(new int[] {2}), "a-t does not apply at s");
  }
}
