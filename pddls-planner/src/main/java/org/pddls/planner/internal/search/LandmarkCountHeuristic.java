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
 */
final class LandmarkCountHeuristic {

  private final RelaxedTask relaxed;
  private final LandmarkGraph graph;
  private final int words;
  private long[] reached;
  private final int[] preferredStamp;
  private final int[] opStamp;
  private int stamp;
  private final boolean[] holds;

  LandmarkCountHeuristic(RelaxedTask relaxed, LandmarkGraph graph) {
    this.relaxed = relaxed;
    this.graph = graph;
    this.words = Math.max(1, (graph.size() + 63) >>> 6);
    preferredStamp = new int[relaxed.task.actionCount];
    opStamp = new int[relaxed.operatorCount];
    holds = new boolean[graph.size()];
  }

  LandmarkGraph graph() {
    return graph;
  }

  /**
   * The landmark count of {@code state}, whose parent on the search path had the reached landmarks
   * {@code parentReached} (null for the initial state); {@link #reached()} then holds the state's.
   */
  double evaluate(long[] state, long[] parentReached) {
    if (++stamp == Integer.MAX_VALUE) {
      java.util.Arrays.fill(preferredStamp, 0);
      java.util.Arrays.fill(opStamp, 0);
      stamp = 1;
    }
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
    int h = 0;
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
        h++;
        markPreferred(state, i);
      }
    }
    return h;
  }

  /** The reached landmarks of the state evaluated last. */
  long[] reached() {
    return reached;
  }

  boolean isPreferred(int action) {
    return preferredStamp[action] == stamp;
  }

  private boolean neededBeforeUnreached(long[] now, int i) {
    for (int k = graph.childStart[i], end = graph.childStart[i + 1]; k < end; k++) {
      if (!isSet(now, graph.child[k])) {
        return true;
      }
    }
    return false;
  }

  private void markPreferred(long[] state, int landmark) {
    for (int o : graph.achievers[landmark]) {
      if (opStamp[o] == stamp) {
        continue;
      }
      opStamp[o] = stamp;
      if (applicable(state, o)) {
        preferredStamp[relaxed.action[o]] = stamp;
      }
    }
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
