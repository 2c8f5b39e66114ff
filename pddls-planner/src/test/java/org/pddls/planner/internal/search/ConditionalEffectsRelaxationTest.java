package org.pddls.planner.internal.search;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/**
 * A conditional effect is a relaxed operator of its own whose preconditions are its action's and its
 * condition's, as Fast Downward relaxes it: the heuristic pays for making the condition true.
 */
class ConditionalEffectsRelaxationTest {

  /** (fire) adds (won) only when (armed), which (arm) adds; (fire) always adds (fired). */
  private static CompiledTask armAndFire(boolean negatedCondition) {
    TaskBuilder t = new TaskBuilder().init(negatedCondition ? "(safe)" : "(idle)").goal("(won)");
    t.action("arm").add("(armed)").del("(safe)").done();
    t.action("fire").add("(fired)")
        .when(negatedCondition ? t.when(new String[0], "(safe)") : t.when(new String[] {"(armed)"}),
            new String[] {"(won)"})
        .done();
    return new CompiledTask(t.build());
  }

  @Test
  void theEffectConditionIsAPreconditionOfTheRelaxedEffect() {
    CompiledTask task = armAndFire(false);
    FfHeuristic ff = new FfHeuristic(new RelaxedTask(task), CostType.ONE);
    assertEquals(2.0, ff.evaluate(task.initialWords.clone(), task.initialValues.clone()));
    assertTrue(ff.isPreferred(0), "arm makes the condition true and is applicable");
    // As in Fast Downward, preferred means the relaxed operator's preconditions hold, the condition included.
    assertFalse(ff.isPreferred(1), "fire's effect on the goal still waits for (armed)");
  }

  @Test
  void aNegatedEffectConditionNeedsItsDeleter() {
    CompiledTask task = armAndFire(true);
    assertEquals(2.0, new FfHeuristic(new RelaxedTask(task), CostType.ONE)
        .evaluate(task.initialWords.clone(), task.initialValues.clone()));
  }
}
