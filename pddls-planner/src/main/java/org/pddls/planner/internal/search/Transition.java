package org.pddls.planner.internal.search;

import org.pddls.planner.internal.task.NumericEffect;

/**
 * Applies an action to a state as the task contract says: every effect condition is read in the
 * state before, deletes go before adds, numeric updates are simultaneous (right-hand sides read in
 * the state before), and an update to an undefined value makes the action inapplicable. The derived
 * facts of the successor are then computed from its other facts ({@link AxiomEvaluator}).
 */
final class Transition {

  private final CompiledTask task;
  private final IntList firing = new IntList();

  Transition(CompiledTask task) {
    this.task = task;
  }

  /**
   * Writes the successor of {@code state} under {@code action} (whose precondition holds) into
   * {@code outState}/{@code outValues}; false when the action is not applicable after all (an update
   * or its cost is undefined).
   */
  boolean apply(int action, long[] state, double[] values, long[] outState, double[] outValues) {
    if (!applyEffects(action, state, values, outState, outValues)) {
      return false;
    }
    task.axioms.derive(outState, values.length == 0 ? values : outValues);
    return true;
  }

  private boolean applyEffects(int action, long[] state, double[] values, long[] outState, double[] outValues) {
    CompiledTask.WhenEffect[] when = task.whenEffects[action];
    firing.clear();
    for (int e = 0; e < when.length; e++) {
      CompiledTask.WhenEffect effect = when[e];
      if (CompiledTask.allHold(state, effect.conditionPositive())
          && CompiledTask.noneHolds(state, effect.conditionNegative())
          && CompiledTask.allHold(values, effect.conditionNumeric())) {
        firing.add(e);
      }
    }
    System.arraycopy(state, 0, outState, 0, state.length);
    clear(outState, task.delete[action]);
    for (int i = 0; i < firing.size(); i++) {
      clear(outState, when[firing.get(i)].delete());
    }
    set(outState, task.add[action]);
    for (int i = 0; i < firing.size(); i++) {
      set(outState, when[firing.get(i)].add());
    }
    if (values.length == 0) {
      return true;
    }
    if (Double.isNaN(task.cost(action, values))) {
      return false;
    }
    System.arraycopy(values, 0, outValues, 0, values.length);
    if (!update(task.numericEffects[action], values, outValues)) {
      return false;
    }
    for (int i = 0; i < firing.size(); i++) {
      if (!update(when[firing.get(i)].numeric(), values, outValues)) {
        return false;
      }
    }
    return true;
  }

  // Two increases of one variable add up (outValues holds the running value); an assignment reads
  // only the state before.
  private static boolean update(NumericEffect[] effects, double[] before, double[] out) {
    for (NumericEffect effect : effects) {
      int v = effect.variable();
      double updated = effect.apply(out[v], before) + 0.0;
      if (Double.isNaN(updated)) {
        return false;
      }
      out[v] = updated;
    }
    return true;
  }

  private static void clear(long[] state, int[] facts) {
    for (int f : facts) {
      state[f >>> 6] &= ~(1L << f);
    }
  }

  private static void set(long[] state, int[] facts) {
    for (int f : facts) {
      state[f >>> 6] |= 1L << f;
    }
  }
}
