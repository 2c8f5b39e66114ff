package org.pddls.planner.internal.search;

/**
 * Finds the actions applicable in a state without testing every action: each action is filed under
 * one of its positive precondition facts (the one fewest actions require, which tends to be the
 * rarely true one: {@code (ontable b)} rather than {@code (handempty)}), and only actions filed under
 * a fact true in the state are tested. Actions without a positive precondition are tested always.
 */
final class SuccessorGenerator {

  private final CompiledTask task;
  private final int[] start;
  private final int[] filed;
  private final int[] unconditioned;

  SuccessorGenerator(CompiledTask task) {
    this.task = task;
    int[] demand = new int[task.factCount];
    for (int a = 0; a < task.actionCount; a++) {
      for (int f : task.prePositive[a]) {
        demand[f]++;
      }
    }
    int[] key = new int[task.actionCount];
    int[] count = new int[task.factCount + 1];
    IntList free = new IntList();
    for (int a = 0; a < task.actionCount; a++) {
      int best = -1;
      for (int f : task.prePositive[a]) {
        if (best < 0 || demand[f] < demand[best]) {
          best = f;
        }
      }
      key[a] = best;
      if (best < 0) {
        free.add(a);
      } else {
        count[best + 1]++;
      }
    }
    for (int f = 0; f < task.factCount; f++) {
      count[f + 1] += count[f];
    }
    start = count.clone();
    filed = new int[start[task.factCount]];
    int[] next = count;
    for (int a = 0; a < task.actionCount; a++) {
      if (key[a] >= 0) {
        filed[next[key[a]]++] = a;
      }
    }
    unconditioned = free.toArray();
  }

  /** Appends the actions applicable in the state to {@code out}, in a fixed order. */
  void applicable(long[] state, double[] values, IntList out) {
    out.clear();
    for (int w = 0; w < state.length; w++) {
      long bits = state[w];
      while (bits != 0) {
        int fact = (w << 6) + Long.numberOfTrailingZeros(bits);
        bits &= bits - 1;
        for (int i = start[fact], end = start[fact + 1]; i < end; i++) {
          int a = filed[i];
          if (preconditionHolds(a, state, values)) {
            out.add(a);
          }
        }
      }
    }
    for (int a : unconditioned) {
      if (preconditionHolds(a, state, values)) {
        out.add(a);
      }
    }
  }

  private boolean preconditionHolds(int a, long[] state, double[] values) {
    return task.applicable(a, state, values);
  }
}
