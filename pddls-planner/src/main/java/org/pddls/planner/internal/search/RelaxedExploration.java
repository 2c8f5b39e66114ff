package org.pddls.planner.internal.search;

import java.util.Arrays;

/**
 * What every relaxed evaluator shares, as Fast Downward's relaxation heuristic: a Dijkstra exploration
 * of the {@link RelaxedTask} from a state, facts reached in cost order. Each operator keeps a counter of
 * unreached preconditions and fires when it drops to zero; an operator's cost is its base cost plus the
 * sum ({@link #additive()}) or the maximum of its preconditions' costs. Subclasses say how the goal
 * facts' costs make the estimate.
 *
 * <p>Because the relaxation only ever makes more true, an unreachable goal fact (a positive one, or a
 * negated one no operator can reach) proves a dead end ({@link Evaluator#INFINITE}), so pruning such states keeps every search complete. All arrays are
 * allocated once: an evaluation allocates nothing, and "stamps" (the evaluation's number) replace
 * clearing per-fact arrays. One instance serves one search thread.
 */
abstract class RelaxedExploration implements Evaluator {

  /** Above this action cost, a bucket per cost value wastes more than a heap costs. */
  private static final double MAX_BUCKET_COST = 10_000;

  final RelaxedTask relaxed;
  final CompiledTask task;
  private final CostType costType;

  /** Per operator, its action's cost under {@link #costType}; refreshed per state for dynamic costs. */
  final double[] baseCost;
  private final int[] dynamicOps;

  // Per-evaluation scratch.
  private final int[] unreached;
  private final double[] opCost;
  final double[] factCost;
  private final int[] factStamp;
  private final int[] closedStamp;
  /** The operator that reached each fact most cheaply, -1 for facts true in the state. */
  final int[] supporter;
  private final FactQueue queue;
  /** The current evaluation's number; per-fact data with another stamp are stale. */
  int stamp;

  RelaxedExploration(RelaxedTask relaxed, CostType costType) {
    this.relaxed = relaxed;
    this.task = relaxed.task;
    this.costType = costType;
    int ops = relaxed.operatorCount;
    IntList dynamic = new IntList();
    baseCost = new double[ops];
    for (int o = 0; o < ops; o++) {
      int a = relaxed.action[o];
      double c = a == RelaxedTask.AXIOM ? 0.0 : task.constantCost[a];
      if (a == RelaxedTask.AXIOM) {
        baseCost[o] = 0.0; // whatever the cost type, as Fast Downward counts axioms
      } else if (c == c || costType == CostType.ONE) {
        baseCost[o] = costType.of(c);
      } else {
        dynamic.add(o);
      }
    }
    dynamicOps = dynamic.toArray();
    boolean integral = dynamicOps.length == 0;
    for (int o = 0; o < ops && integral; o++) {
      integral = baseCost[o] == Math.rint(baseCost[o]) && baseCost[o] <= MAX_BUCKET_COST;
    }
    queue = new FactQueue(integral);
    unreached = new int[ops];
    opCost = new double[ops];
    factCost = new double[relaxed.factCount];
    factStamp = new int[relaxed.factCount];
    closedStamp = new int[relaxed.factCount];
    supporter = new int[relaxed.factCount];
  }

  /** True: an operator costs the sum of its preconditions' costs (h_add); false: their maximum (h_max). */
  abstract boolean additive();

  /** The estimate once every positive goal fact has been reached; {@link #factCost} holds their costs. */
  abstract double estimate(long[] state, double[] values);

  /** The estimate of a state where every positive goal fact holds. */
  abstract double satisfied(double[] values);

  @Override
  public final double evaluate(long[] state, double[] values) {
    int s = ++stamp;
    if (s == Integer.MAX_VALUE) {
      resetStamps();
    }
    for (int o : dynamicOps) {
      double c = task.dynamicCost[relaxed.action[o]].evaluate(values);
      // An undefined cost makes the action inapplicable in this state; in the relaxation it is only
      // optimistic to let it cost nothing.
      baseCost[o] = c == c ? costType.of(c) : 0.0;
    }
    int goalsLeft = 0;
    for (int g : relaxed.goal) {
      if (!relaxed.holds(state, g)) {
        goalsLeft++;
      }
    }
    if (goalsLeft == 0) {
      return satisfied(values);
    }
    return explore(state, goalsLeft) ? estimate(state, values) : INFINITE;
  }

  /** Reaches facts from the state until every goal fact is reached (true) or nothing more is (false). */
  private boolean explore(long[] state, int goalsLeft) {
    int s = stamp;
    // Bulk copies: on tasks with tens of thousands of operators this reset is a good part of an evaluation.
    System.arraycopy(relaxed.preconditionCount, 0, unreached, 0, relaxed.operatorCount);
    Arrays.fill(opCost, 0.0);
    queue.clear();
    for (int o : relaxed.withoutPreconditions) {
      fire(o, baseCost[o]);
    }
    // True facts cost 0, the least any fact can cost: reach them before anything from the queue.
    for (int w = 0; w < state.length; w++) {
      long bits = state[w];
      while (bits != 0) {
        int f = (w << 6) + Long.numberOfTrailingZeros(bits);
        bits &= bits - 1;
        factStamp[f] = s;
        factCost[f] = 0.0;
        supporter[f] = -1;
      }
    }
    int base = task.factCount;
    for (int k = 0; k < relaxed.negated.length; k++) {
      if (!CompiledTask.has(state, relaxed.negated[k])) {
        factStamp[base + k] = s;
        factCost[base + k] = 0.0;
        supporter[base + k] = -1;
      }
    }
    for (int w = 0; w < state.length; w++) {
      long bits = state[w];
      while (bits != 0) {
        int f = (w << 6) + Long.numberOfTrailingZeros(bits);
        bits &= bits - 1;
        reach(f, 0.0);
      }
    }
    for (int k = 0; k < relaxed.negated.length; k++) {
      if (!CompiledTask.has(state, relaxed.negated[k])) {
        reach(base + k, 0.0);
      }
    }
    while (goalsLeft > 0 && !queue.isEmpty()) {
      double c = queue.topKey();
      int f = queue.topFact();
      queue.pop();
      if (closedStamp[f] == s || c > factCost[f]) {
        continue;
      }
      if (relaxed.goalFact[f]) {
        goalsLeft--;
      }
      reach(f, c);
    }
    return goalsLeft == 0;
  }

  private void reach(int f, double c) {
    closedStamp[f] = stamp;
    boolean sum = additive();
    for (int i = relaxed.needStart[f], end = relaxed.needStart[f + 1]; i < end; i++) {
      int o = relaxed.needOps[i];
      if (sum) {
        opCost[o] += c;
      } else {
        opCost[o] = c; // facts are reached in cost order, so the last one is the maximum
      }
      if (--unreached[o] == 0) {
        fire(o, opCost[o] + baseCost[o]);
      }
    }
  }

  private void fire(int o, double cost) {
    int s = stamp;
    for (int i = relaxed.addStart[o], end = relaxed.addStart[o + 1]; i < end; i++) {
      int g = relaxed.add[i];
      if (factStamp[g] != s || cost < factCost[g]) {
        factStamp[g] = s;
        factCost[g] = cost;
        supporter[g] = o;
        queue.push(cost, g);
      }
    }
  }

  /**
   * +1 per numeric goal condition not yet true, so that greedy search sees progress towards numeric
   * goals the relaxation ignores. Not admissible (an action of cost 0, or one that satisfies several
   * numeric conditions at once, makes it overestimate), so h_max leaves it out.
   */
  final double numericGoalsLeft(double[] values) {
    return task.unsatisfiedNumericGoals(values);
  }

  /** Clears every stamped array of this class and of the subclass; the next stamp is 1. */
  void resetStamps() {
    Arrays.fill(factStamp, 0);
    Arrays.fill(closedStamp, 0);
    stamp = 1;
  }
}
