package org.pddls.planner.internal.search;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import org.junit.jupiter.api.Test;
import org.pddls.planner.PlannerSettings;
import org.pddls.planner.PlanningResult.NoPlanReason;
import org.pddls.planner.internal.task.GroundTask;

/**
 * Negative conditions enter the relaxation as Fast Downward's negated atoms: "not p" is reached by the
 * actions that delete p, so the heuristic counts them and can prove dead ends they cause.
 */
class NegatedFactsRelaxationTest {

  /** (win) needs (not (locked)); only (unlock) deletes (locked). */
  private static GroundTask lockedDoor(boolean unlockable) {
    TaskBuilder t = new TaskBuilder().init("(locked)").goal("(won)");
    if (unlockable) {
      t.action("unlock").pre("(locked)").del("(locked)").done();
    }
    return t.action("win").not("(locked)").add("(won)").done().build();
  }

  private static double[] values(CompiledTask task) {
    return task.initialValues.clone();
  }

  @Test
  void theDeleterOfANegatedPreconditionIsInTheRelaxedPlan() {
    CompiledTask task = new CompiledTask(lockedDoor(true));
    FfHeuristic ff = new FfHeuristic(new RelaxedTask(task), CostType.ONE);
    assertEquals(2.0, ff.evaluate(task.initialWords.clone(), values(task)));
    assertTrue(ff.isPreferred(0), "unlock is applicable and in the relaxed plan");
    assertFalse(ff.isPreferred(1), "win is not applicable yet");
    assertEquals(2.0, new AdditiveHeuristic(new RelaxedTask(task), CostType.ONE)
        .evaluate(task.initialWords.clone(), values(task)));
    assertEquals(2.0, new MaxHeuristic(new RelaxedTask(task), CostType.ONE)
        .evaluate(task.initialWords.clone(), values(task)));
  }

  @Test
  void aNegatedPreconditionNothingReachesIsADeadEnd() {
    CompiledTask task = new CompiledTask(lockedDoor(false));
    assertEquals(Evaluator.INFINITE, new FfHeuristic(new RelaxedTask(task), CostType.ONE)
        .evaluate(task.initialWords.clone(), values(task)));
    SearchResult result = Search.run(lockedDoor(false), PlannerSettings.builder().timeout(Duration.ofSeconds(20)).build());
    assertEquals(NoPlanReason.UNSOLVABLE, ((SearchResult.Failed) result).reason());
  }

  @Test
  void aNegativeGoalCountsItsDeleter() {
    TaskBuilder t = new TaskBuilder().init("(locked)");
    t.goal(t.when(new String[0], "(locked)"));
    CompiledTask task = new CompiledTask(t.action("unlock").pre("(locked)").del("(locked)").done().build());
    assertEquals(1.0, new FfHeuristic(new RelaxedTask(task), CostType.ONE)
        .evaluate(task.initialWords.clone(), values(task)));
  }
}
