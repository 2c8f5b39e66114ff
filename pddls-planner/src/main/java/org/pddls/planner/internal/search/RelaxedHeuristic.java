package org.pddls.planner.internal.search;

import java.util.Arrays;

/**
 * h_FF (relaxed plan from h_add best supporters) with helpful actions, or h_max, over the delete
 * relaxation: negative and numeric conditions count as true (optimistic), a conditional effect fires
 * once its action's and its own positive condition facts are reached. Each relaxed operator is one
 * action's unconditional adds or one conditional effect's adds; it keeps a counter of unreached
 * preconditions and fires when it drops to zero, in cost order (Dijkstra over facts).
 *
 * <p>Because the relaxation only ever makes more true, h = ∞ (a positive goal fact unreachable)
 * proves a dead end, so pruning such states keeps every search complete. All arrays are allocated
 * once: an evaluation allocates nothing, and "stamps" (the evaluation's number) replace clearing
 * per-fact arrays.
 */
final class RelaxedHeuristic {

  /** How an action's cost enters the heuristic. */
  enum CostType {
    /** Every action costs 1 (unit-cost tasks). */
    ONE,
    /** cost + 1, as LAMA's first iteration: cost-sensitive, yet zero-cost actions still count. */
    PLUS_ONE,
    /** The action's cost (for f = g + w·h and the admissible h_max). */
    NORMAL
  }

  enum Kind { FF, MAX }

  static final double INFINITE = Double.POSITIVE_INFINITY;

  /** Above this action cost, a bucket per cost value wastes more than a heap costs. */
  private static final double MAX_BUCKET_COST = 10_000;

  private final CompiledTask task;
  private final Kind kind;
  private final CostType costType;

  // Relaxed operators in compressed rows.
  private final int opCount;
  private final int[] opAction;
  private final int[] opPreStart;
  private final int[] opPre;
  private final int[] opAddStart;
  private final int[] opAdd;
  private final int[] zeroPreOps;
  private final double[] opBaseCost;
  private final int[] dynamicOps;
  // fact -> operators that need it
  private final int[] needStart;
  private final int[] needOps;

  private final int[] goal;
  private final boolean[] goalFact;

  // Per-evaluation scratch.
  private final int[] preconditionCount;
  private final int[] unreached;
  private final double[] opCost;
  private final double[] factCost;
  private final int[] factStamp;
  private final int[] closedStamp;
  private final int[] supporter;
  private final int[] markStamp;
  private final int[] actionStamp;
  private final int[] stack;
  private final FactQueue queue;
  private int stamp;

  private final int[] preferredStamp;
  private int preferredRound;

  RelaxedHeuristic(CompiledTask task, Kind kind, CostType costType) {
    this.task = task;
    this.kind = kind;
    this.costType = costType;
    IntList action = new IntList();
    IntList preStart = new IntList();
    IntList pre = new IntList();
    IntList addStart = new IntList();
    IntList adds = new IntList();
    for (int a = 0; a < task.actionCount; a++) {
      if (task.add[a].length > 0) {
        action.add(a);
        preStart.add(pre.size());
        pre.addAll(task.prePositive[a]);
        addStart.add(adds.size());
        adds.addAll(task.add[a]);
      }
      for (CompiledTask.WhenEffect effect : task.whenEffects[a]) {
        if (effect.add().length > 0) {
          action.add(a);
          preStart.add(pre.size());
          pre.addAll(union(task.prePositive[a], effect.conditionPositive()));
          addStart.add(adds.size());
          adds.addAll(effect.add());
        }
      }
    }
    opCount = action.size();
    preStart.add(pre.size());
    addStart.add(adds.size());
    opAction = action.toArray();
    opPreStart = preStart.toArray();
    opPre = pre.toArray();
    opAddStart = addStart.toArray();
    opAdd = adds.toArray();

    IntList zero = new IntList();
    IntList dynamic = new IntList();
    opBaseCost = new double[opCount];
    int[] needCount = new int[task.factCount + 1];
    for (int o = 0; o < opCount; o++) {
      if (opPreStart[o] == opPreStart[o + 1]) {
        zero.add(o);
      }
      for (int i = opPreStart[o]; i < opPreStart[o + 1]; i++) {
        needCount[opPre[i] + 1]++;
      }
      double c = task.constantCost[opAction[o]];
      if (c == c || costType == CostType.ONE) {
        opBaseCost[o] = transform(c);
      } else {
        dynamic.add(o);
      }
    }
    zeroPreOps = zero.toArray();
    boolean integral = dynamic.size() == 0;
    for (int o = 0; o < opCount && integral; o++) {
      integral = opBaseCost[o] == Math.rint(opBaseCost[o]) && opBaseCost[o] <= MAX_BUCKET_COST;
    }
    queue = new FactQueue(integral);
    dynamicOps = dynamic.toArray();
    for (int f = 0; f < task.factCount; f++) {
      needCount[f + 1] += needCount[f];
    }
    needStart = needCount.clone();
    needOps = new int[needStart[task.factCount]];
    for (int o = 0; o < opCount; o++) {
      for (int i = opPreStart[o]; i < opPreStart[o + 1]; i++) {
        needOps[needCount[opPre[i]]++] = o;
      }
    }
    goal = task.goalPositive;
    goalFact = new boolean[task.factCount];
    for (int g : goal) {
      goalFact[g] = true;
    }

    unreached = new int[opCount];
    preconditionCount = new int[opCount];
    for (int o = 0; o < opCount; o++) {
      preconditionCount[o] = opPreStart[o + 1] - opPreStart[o];
    }
    opCost = new double[opCount];
    factCost = new double[task.factCount];
    factStamp = new int[task.factCount];
    closedStamp = new int[task.factCount];
    supporter = new int[task.factCount];
    markStamp = new int[task.factCount];
    actionStamp = new int[task.actionCount];
    stack = new int[task.factCount + 1];
    preferredStamp = new int[task.actionCount];
  }

  private static int[] union(int[] a, int[] b) {
    // Both sorted: merge without duplicates.
    int[] out = new int[a.length + b.length];
    int i = 0;
    int j = 0;
    int n = 0;
    while (i < a.length || j < b.length) {
      int next;
      if (j >= b.length || (i < a.length && a[i] < b[j])) {
        next = a[i++];
      } else if (i >= a.length || b[j] < a[i]) {
        next = b[j++];
      } else {
        next = a[i++];
        j++;
      }
      if (n == 0 || out[n - 1] != next) {
        out[n++] = next;
      }
    }
    return Arrays.copyOf(out, n);
  }

  private double transform(double cost) {
    return switch (costType) {
      case ONE -> 1.0;
      case PLUS_ONE -> Math.max(0.0, cost) + 1.0;
      case NORMAL -> Math.max(0.0, cost);
    };
  }

  /**
   * The heuristic value of the state, ∞ for a proved dead end. For h_FF, the helpful actions found on
   * the way are then answered by {@link #isPreferred}.
   */
  double evaluate(long[] state, double[] values) {
    int s = ++stamp;
    if (s == Integer.MAX_VALUE) {
      resetStamps();
      s = stamp;
    }
    preferredRound = s;
    for (int o : dynamicOps) {
      double c = task.dynamicCost[opAction[o]].evaluate(values);
      // An undefined cost makes the action inapplicable in this state; in the relaxation it is only
      // optimistic to let it cost nothing.
      opBaseCost[o] = c == c ? transform(c) : 0.0;
    }
    // Bulk copies: on tasks with tens of thousands of operators this reset is a good part of an evaluation.
    System.arraycopy(preconditionCount, 0, unreached, 0, opCount);
    Arrays.fill(opCost, 0.0);
    int goalsLeft = 0;
    for (int g : goal) {
      if (!CompiledTask.has(state, g)) {
        goalsLeft++;
      }
    }
    if (goalsLeft == 0) {
      return numericPart(values);
    }
    queue.clear();
    for (int o : zeroPreOps) {
      fire(o, opBaseCost[o]);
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
    for (int w = 0; w < state.length; w++) {
      long bits = state[w];
      while (bits != 0) {
        int f = (w << 6) + Long.numberOfTrailingZeros(bits);
        bits &= bits - 1;
        reach(f, 0.0);
      }
    }
    while (goalsLeft > 0 && !queue.isEmpty()) {
      double c = queue.topKey();
      int f = queue.topFact();
      queue.pop();
      if (closedStamp[f] == s || c > factCost[f]) {
        continue;
      }
      if (goalFact[f]) {
        goalsLeft--;
      }
      reach(f, c);
    }
    if (goalsLeft > 0) {
      return INFINITE;
    }
    return (kind == Kind.MAX ? maxOverGoal() : relaxedPlanCost(state)) + (kind == Kind.FF ? numericPart(values) : 0);
  }

  /**
   * +1 per numeric goal condition not yet true, so that greedy search sees progress towards numeric
   * goals the relaxation ignores. Not admissible (an action of cost 0, or one that satisfies several
   * numeric conditions at once, makes it overestimate), so h_max leaves it out.
   */
  private double numericPart(double[] values) {
    return kind == Kind.FF ? task.unsatisfiedNumericGoals(values) : 0.0;
  }

  private void reach(int f, double c) {
    int s = stamp;
    closedStamp[f] = s;
    for (int i = needStart[f], end = needStart[f + 1]; i < end; i++) {
      int o = needOps[i];
      if (kind == Kind.MAX) {
        opCost[o] = c; // facts are reached in cost order, so the last one is the maximum
      } else {
        opCost[o] += c;
      }
      if (--unreached[o] == 0) {
        fire(o, opCost[o] + opBaseCost[o]);
      }
    }
  }

  private void fire(int o, double cost) {
    int s = stamp;
    for (int i = opAddStart[o], end = opAddStart[o + 1]; i < end; i++) {
      int g = opAdd[i];
      if (factStamp[g] != s || cost < factCost[g]) {
        factStamp[g] = s;
        factCost[g] = cost;
        supporter[g] = o;
        queue.push(cost, g);
      }
    }
  }

  private double maxOverGoal() {
    double h = 0;
    for (int g : goal) {
      h = Math.max(h, factCost[g]);
    }
    return h;
  }

  /** Sum of the costs of the actions of the relaxed plan; marks its applicable ones as helpful. */
  private double relaxedPlanCost(long[] state) {
    int s = stamp;
    int top = 0;
    double h = 0;
    for (int g : goal) {
      if (!CompiledTask.has(state, g) && markStamp[g] != s) {
        markStamp[g] = s;
        stack[top++] = g;
      }
    }
    while (top > 0) {
      int f = stack[--top];
      int o = supporter[f];
      int a = opAction[o];
      if (actionStamp[a] != s) {
        actionStamp[a] = s;
        h += opBaseCost[o];
      }
      boolean applicableNow = true;
      for (int i = opPreStart[o], end = opPreStart[o + 1]; i < end; i++) {
        int p = opPre[i];
        if (!CompiledTask.has(state, p)) {
          applicableNow = false;
          if (markStamp[p] != s) {
            markStamp[p] = s;
            stack[top++] = p;
          }
        }
      }
      if (applicableNow) {
        preferredStamp[a] = s;
      }
    }
    return h;
  }

  /** Whether the last evaluation found the action helpful (in the relaxed plan, applicable now). */
  boolean isPreferred(int action) {
    return preferredStamp[action] == preferredRound;
  }

  private void resetStamps() {
    Arrays.fill(factStamp, 0);
    Arrays.fill(closedStamp, 0);
    Arrays.fill(markStamp, 0);
    Arrays.fill(actionStamp, 0);
    Arrays.fill(preferredStamp, 0);
    stamp = 1;
  }
}
