package org.pddls.planner.internal.search;

import java.util.ArrayList;
import java.util.List;
import org.pddls.planner.internal.task.Condition;
import org.pddls.planner.internal.task.ConditionalEffect;
import org.pddls.planner.internal.task.GroundAction;
import org.pddls.planner.internal.task.GroundTask;
import org.pddls.planner.internal.task.NumericCondition;
import org.pddls.planner.internal.task.NumericEffect;
import org.pddls.planner.internal.task.NumericExpr;

/**
 * The ground task flattened into arrays, read by every part of the search: the records of the task
 * contract are convenient to build but cost a list traversal and a boxed call per access in the inner
 * loops. Unconditional effects of an action are merged so that the common STRIPS case applies an
 * action without looking at any condition.
 */
final class CompiledTask {

  static final int[] NONE = new int[0];
  static final NumericCondition[] NO_CONDITIONS = new NumericCondition[0];
  static final NumericEffect[] NO_EFFECTS = new NumericEffect[0];
  private static final WhenEffect[] NO_WHEN = new WhenEffect[0];

  /** An effect with a condition: fires when the condition holds in the state before the action. */
  record WhenEffect(int[] conditionPositive, int[] conditionNegative, NumericCondition[] conditionNumeric,
      int[] add, int[] delete, NumericEffect[] numeric) {}

  final GroundTask task;
  final int factCount;
  final int numericCount;
  final int words;
  final int actionCount;

  final int[][] prePositive;
  final int[][] preNegative;
  final NumericCondition[][] preNumeric;
  final int[][] add;
  final int[][] delete;
  final NumericEffect[][] numericEffects;
  final WhenEffect[][] whenEffects;
  /** The cost when it is a constant, else NaN and {@link #dynamicCost} holds the expression. */
  final double[] constantCost;
  final NumericExpr[] dynamicCost;
  final boolean hasDynamicCosts;

  final int[] goalPositive;
  final int[] goalNegative;
  final NumericCondition[] goalNumeric;

  final long[] initialWords;
  final double[] initialValues;
  /**
   * The task's axioms: every state, the initial one too, holds the facts they derive. It keeps scratch
   * arrays, so a compiled task serves one search thread (as {@link Search} makes one per run).
   */
  final AxiomEvaluator axioms;

  CompiledTask(GroundTask task) {
    this.task = task;
    factCount = task.facts().size();
    numericCount = task.numericVariables().size();
    words = Math.max(1, (factCount + 63) >>> 6);
    List<GroundAction> actions = task.actions();
    actionCount = actions.size();
    prePositive = new int[actionCount][];
    preNegative = new int[actionCount][];
    preNumeric = new NumericCondition[actionCount][];
    add = new int[actionCount][];
    delete = new int[actionCount][];
    numericEffects = new NumericEffect[actionCount][];
    whenEffects = new WhenEffect[actionCount][];
    constantCost = new double[actionCount];
    dynamicCost = new NumericExpr[actionCount];
    boolean dynamic = false;
    for (int a = 0; a < actionCount; a++) {
      GroundAction action = actions.get(a);
      Condition pre = action.precondition();
      prePositive[a] = pre.positive();
      preNegative[a] = pre.negative();
      preNumeric[a] = pre.numeric().toArray(NO_CONDITIONS);
      compileEffects(a, action.effects());
      if (action.cost() instanceof NumericExpr.Constant constant) {
        constantCost[a] = constant.value();
      } else {
        constantCost[a] = Double.NaN;
        dynamicCost[a] = action.cost();
        dynamic = true;
      }
    }
    hasDynamicCosts = dynamic;
    goalPositive = task.goal().positive();
    goalNegative = task.goal().negative();
    goalNumeric = task.goal().numeric().toArray(NO_CONDITIONS);
    initialWords = new long[words];
    task.initialFacts().stream().forEach(f -> initialWords[f >>> 6] |= 1L << f);
    initialValues = normalize(task.initialValues());
    axioms = new AxiomEvaluator(task.axioms(), factCount, words);
    axioms.derive(initialWords, initialValues);
  }

  private void compileEffects(int a, List<ConditionalEffect> effects) {
    if (effects.size() == 1 && effects.get(0).condition().isTrue()) {
      // Most actions: one unconditional effect, taken as it is (no lists to gather parts in).
      ConditionalEffect only = effects.get(0);
      add[a] = only.add().clone();
      delete[a] = only.delete().clone();
      numericEffects[a] = only.numeric().toArray(NO_EFFECTS);
      whenEffects[a] = NO_WHEN;
      return;
    }
    IntList adds = new IntList();
    IntList deletes = new IntList();
    List<NumericEffect> numeric = new ArrayList<>();
    List<WhenEffect> when = new ArrayList<>();
    for (ConditionalEffect effect : effects) {
      Condition c = effect.condition();
      if (c.isTrue()) {
        adds.addAll(effect.add());
        deletes.addAll(effect.delete());
        numeric.addAll(effect.numeric());
      } else {
        when.add(new WhenEffect(c.positive(), c.negative(), c.numeric().toArray(NO_CONDITIONS),
            effect.add(), effect.delete(), effect.numeric().toArray(NO_EFFECTS)));
      }
    }
    add[a] = adds.toArray();
    delete[a] = deletes.toArray();
    numericEffects[a] = numeric.toArray(NO_EFFECTS);
    whenEffects[a] = when.isEmpty() ? NO_WHEN : when.toArray(NO_WHEN);
  }

  /** -0.0 and 0.0 are the same value, so they must be the same state. */
  static double[] normalize(double[] values) {
    for (int i = 0; i < values.length; i++) {
      values[i] = values[i] + 0.0;
    }
    return values;
  }

  static boolean has(long[] state, int fact) {
    return (state[fact >>> 6] & (1L << fact)) != 0;
  }

  static boolean allHold(long[] state, int[] facts) {
    for (int f : facts) {
      if ((state[f >>> 6] & (1L << f)) == 0) {
        return false;
      }
    }
    return true;
  }

  static boolean noneHolds(long[] state, int[] facts) {
    for (int f : facts) {
      if ((state[f >>> 6] & (1L << f)) != 0) {
        return false;
      }
    }
    return true;
  }

  static boolean allHold(double[] values, NumericCondition[] conditions) {
    for (NumericCondition c : conditions) {
      if (!c.holds(values)) {
        return false;
      }
    }
    return true;
  }

  /** The action's cost in a state; NaN when it reads an undefined value (then it is not applicable). */
  double cost(int action, double[] values) {
    double c = constantCost[action];
    return c == c ? c : dynamicCost[action].evaluate(values);
  }

  /** Whether the action's precondition holds in the state. */
  boolean applicable(int a, long[] state, double[] values) {
    return allHold(state, prePositive[a]) && noneHolds(state, preNegative[a])
        && (preNumeric[a].length == 0 || allHold(values, preNumeric[a]));
  }

  boolean isGoal(long[] state, double[] values) {
    return allHold(state, goalPositive) && noneHolds(state, goalNegative) && allHold(values, goalNumeric);
  }

  int unsatisfiedNumericGoals(double[] values) {
    int count = 0;
    for (NumericCondition c : goalNumeric) {
      if (!c.holds(values)) {
        count++;
      }
    }
    return count;
  }
}
