package org.pddls.planner.internal.search;

/**
 * LAMA's landmark-count heuristic over a {@link LandmarkGraph}: the landmarks not yet reached on the
 * path to a state, plus those reached but required again (a goal landmark that is false now, or a
 * landmark that is false now and greedy-necessarily ordered before one not yet reached). Path
 * dependent: a state's reached landmarks are its parent's plus those true in the state, so the search
 * passes the parent's set ({@link #evaluate(long[], long[])}) and keeps {@link #reached()} for the
 * state. A disjunctive landmark holds where one of its facts does. Each landmark counts one, as
 * lama-first counts actions. Its preferred operators are the
 * actions whose relaxed operator is applicable in the state and adds a landmark still to be achieved
 * (not reached, or required again).
 *
 * <p>Under a cost type other than {@code ONE} a landmark counts the cost of its cheapest achiever (LAMA
 * 2011's cost-sensitive landmark count, {@code adapt_costs(plusone)} in its anytime iterations), so that
 * the count is in the same unit as the path cost it is weighed against.
 */
final class LandmarkCountHeuristic {

  private final RelaxedTask relaxed;
  private final LandmarkGraph graph;
  private final int words;
  private long[] reached;
  /** The landmarks still to be achieved in the state evaluated last (not reached, or required again). */
  private final long[] future;
  /** The state evaluated last, for {@link #isPreferred(int)}. */
  private long[] state = new long[0];
  /** Per action, its relaxed operators; per relaxed operator, the landmarks it adds a fact of. */
  private final int[][] operatorsOf;
  private final int[][] landmarksAddedBy;
  private final boolean[] holds;
  /** Per landmark, what it counts: 1, or its cheapest achiever's cost under the cost type. */
  private final double[] weight;

  LandmarkCountHeuristic(RelaxedTask relaxed, LandmarkGraph graph) {
    this(relaxed, graph, CostType.ONE);
  }

  LandmarkCountHeuristic(RelaxedTask relaxed, LandmarkGraph graph, CostType costType) {
    this.relaxed = relaxed;
    this.graph = graph;
    this.words = Math.max(1, (graph.size() + 63) >>> 6);
    future = new long[words];
    holds = new boolean[graph.size()];
    // An axiom is no action of the task: it is never preferred.
    operatorsOf = rows(relaxed.task.actionCount, relaxed.operatorCount,
        o -> relaxed.action[o] == RelaxedTask.AXIOM ? new int[0] : new int[] {relaxed.action[o]});
    landmarksAddedBy = rows(relaxed.operatorCount, graph.size(), i -> graph.achievers[i]);
    weight = new double[graph.size()];
    for (int i = 0; i < weight.length; i++) {
      weight[i] = cheapestAchiever(graph.achievers[i], costType);
    }
  }

  /**
   * The least cost of the relaxed operators under the cost type; an axiom, an action whose cost depends on
   * the state, and a landmark without achievers count as a free action would.
   */
  private double cheapestAchiever(int[] achievers, CostType costType) {
    double free = costType.of(0.0);
    if (costType == CostType.ONE || achievers.length == 0) {
      return free;
    }
    double least = Double.POSITIVE_INFINITY;
    for (int o : achievers) {
      int a = relaxed.action[o];
      double c = a == RelaxedTask.AXIOM ? Double.NaN : relaxed.task.constantCost[a];
      least = Math.min(least, c == c ? costType.of(c) : free);
    }
    return least;
  }

  /** Row k of the result lists the j in [0, n) whose {@code keys.apply(j)} contain k. */
  private static int[][] rows(int rowCount, int n, java.util.function.IntFunction<int[]> keys) {
    int[] count = new int[rowCount];
    for (int j = 0; j < n; j++) {
      for (int k : keys.apply(j)) {
        count[k]++;
      }
    }
    int[][] out = new int[rowCount][];
    for (int k = 0; k < rowCount; k++) {
      out[k] = new int[count[k]];
      count[k] = 0;
    }
    for (int j = 0; j < n; j++) {
      for (int k : keys.apply(j)) {
        out[k][count[k]++] = j;
      }
    }
    return out;
  }

  LandmarkGraph graph() {
    return graph;
  }

  /**
   * The landmark count of {@code state}, whose parent on the search path had the reached landmarks
   * {@code parentReached} (null for the initial state); {@link #reached()} then holds the state's.
   */
  double evaluate(long[] state, long[] parentReached) {
    if (this.state.length != state.length) {
      this.state = new long[state.length];
    }
    System.arraycopy(state, 0, this.state, 0, state.length);
    java.util.Arrays.fill(future, 0L);
    int n = graph.size();
    long[] now = parentReached == null ? new long[words] : parentReached.clone();
    boolean[] holds = this.holds;
    for (int i = 0; i < n; i++) {
      holds[i] = graph.holds(relaxed, state, i);
      if (holds[i]) {
        now[i >>> 6] |= 1L << i;
      }
    }
    reached = now;
    double h = 0;
    for (int i = 0; i < n; i++) {
      boolean future;
      if (!isSet(now, i)) {
        future = true;
      } else if (holds[i]) {
        future = false;
      } else {
        future = graph.goal[i] || neededBeforeUnreached(now, i);
      }
      if (future) {
        h += weight[i];
        this.future[i >>> 6] |= 1L << i;
      }
    }
    return h;
  }

  /** The reached landmarks of the state evaluated last. */
  long[] reached() {
    return reached;
  }

  /**
   * Whether the action has a relaxed operator applicable in the state evaluated last that adds a fact of
   * a landmark still to be achieved there. Computed when asked: the search asks only about applicable
   * actions, far fewer than the achievers of every such landmark.
   */
  boolean isPreferred(int action) {
    for (int o : operatorsOf[action]) {
      for (int l : landmarksAddedBy[o]) {
        if (isSet(future, l) && applicable(state, o)) {
          return true;
        }
      }
    }
    return false;
  }

  private boolean neededBeforeUnreached(long[] now, int i) {
    for (int k = graph.childStart[i], end = graph.childStart[i + 1]; k < end; k++) {
      if (!isSet(now, graph.child[k])) {
        return true;
      }
    }
    return false;
  }

  private boolean applicable(long[] state, int o) {
    for (int i = relaxed.preStart[o], end = relaxed.preStart[o + 1]; i < end; i++) {
      if (!relaxed.holds(state, relaxed.pre[i])) {
        return false;
      }
    }
    return true;
  }

  private static boolean isSet(long[] bits, int i) {
    return (bits[i >>> 6] & (1L << i)) != 0;
  }
}
