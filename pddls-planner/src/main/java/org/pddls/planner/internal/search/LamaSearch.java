package org.pddls.planner.internal.search;


/**
 * lama-first's search (Richter and Westphal 2010; Fast Downward's {@code lazy_greedy([hff, hlm],
 * preferred=[hff, hlm])}): lazy greedy best-first search with two heuristics, h_FF and the landmark
 * count, each with an all-successors and a preferred open list, four lists taken in turn. A successor
 * is preferred when either heuristic prefers its action in the parent; it is queued with the parent's
 * two values and evaluated when taken out. Each time either heuristic reaches a new minimum the two
 * preferred lists get {@value #BOOST} turns ahead (boosting).
 *
 * <p>With a finite weight w it is LAMA 2011's {@code lazy_wastar} of the anytime iterations instead: an
 * entry is keyed by g + w·h, g the successor's path cost and h the parent's value, and a state reached
 * again more cheaply is taken again (reopened). Either kind prunes the successors whose g reaches the
 * bound, the cost of the best plan known.
 *
 * <p>The steps and their invariants are {@link LazyGreedySearch}'s, with two values per state; in
 * addition {@code reachedLandmarks[id]} holds the landmarks reached on the path to every evaluated
 * state {@code id}, which the landmark count of its successors starts from.
 */
final class LamaSearch {

  private static final int BOOST = 1000;
  private static final int FF_ALL = 0;
  private static final int FF_PREFERRED = 1;
  private static final int LM_ALL = 2;
  private static final int LM_PREFERRED = 3;

  private final SearchSpace space;
  private final FfHeuristic ff;
  private final LandmarkCountHeuristic landmarks;
  private final CompiledTask task;
  private final StateRegistry registry;
  /** The weight of h in the keys; infinite for greedy search (keys h). */
  private final double weight;
  /** Successors whose path cost reaches it are not queued. */
  private final double bound;
  private final BucketOpenList[] lists = {
      new BucketOpenList(), new BucketOpenList(), new BucketOpenList(), new BucketOpenList()};
  private final int[] priority = new int[4];
  private final IntList applicable = new IntList(256);
  private long[][] reachedLandmarks = new long[1024][];
  private LazySuccessors states;
  private int current;
  private double currentFf;
  private double currentLm;
  private double bestFf;
  private double bestLm;
  private SearchResult result;

  LamaSearch(SearchSpace space, FfHeuristic ff, LandmarkCountHeuristic landmarks) {
    this(space, ff, landmarks, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY);
  }

  LamaSearch(SearchSpace space, FfHeuristic ff, LandmarkCountHeuristic landmarks, double weight, double bound) {
    this.weight = weight;
    this.bound = bound;
    this.space = space;
    this.ff = ff;
    this.landmarks = landmarks;
    this.task = space.task;
    this.registry = space.registry;
  }

  SearchResult run() {
    if (!start()) {
      return result;
    }
    while (true) {
      generateSuccessors();
      if (!fetchNext()) {
        return result;
      }
    }
  }

  private boolean start() {
    states = new LazySuccessors(space, weight != Double.POSITIVE_INFINITY);
    current = states.initial();
    if (task.isGoal(states.state, states.values)) {
      result = space.found(current);
      return false;
    }
    currentFf = ff.evaluate(states.state, states.values);
    currentLm = landmarks.evaluate(states.state, null);
    remember(current, landmarks.reached());
    space.evaluated();
    if (currentFf == Evaluator.INFINITE) {
      result = space.initialDeadEnd();
      return false;
    }
    bestFf = currentFf;
    bestLm = currentLm;
    return true;
  }

  private void generateSuccessors() {
    space.expanded++;
    space.generator.applicable(states.state, states.values, applicable);
    long parentBits = (long) current << 32;
    boolean greedy = weight == Double.POSITIVE_INFINITY;
    double g = registry.g(current);
    for (int i = 0; i < applicable.size(); i++) {
      int a = applicable.get(i);
      space.generated++;
      double successorG = g + task.cost(a, states.values);
      if (successorG >= bound) {
        continue;
      }
      long entry = parentBits | a;
      double ffKey = greedy ? currentFf : successorG + weight * currentFf;
      double lmKey = greedy ? currentLm : successorG + weight * currentLm;
      lists[FF_ALL].push(ffKey, entry);
      lists[LM_ALL].push(lmKey, entry);
      if (ff.isPreferred(a) || landmarks.isPreferred(a)) {
        lists[FF_PREFERRED].push(ffKey, entry);
        lists[LM_PREFERRED].push(lmKey, entry);
      }
    }
  }

  private boolean fetchNext() {
    while (true) {
      int id = states.take(this::nextList);
      if (id < 0) {
        result = states.ended();
        return false;
      }
      int parent = states.lastParent();
      double hFf = ff.evaluate(states.state, states.values);
      space.evaluated();
      if (hFf == Evaluator.INFINITE) {
        continue;
      }
      double hLm = landmarks.evaluate(states.state, reachedLandmarks[parent]);
      remember(id, landmarks.reached());
      boolean progress = false;
      if (hFf < bestFf) {
        bestFf = hFf;
        progress = true;
      }
      if (hLm < bestLm) {
        bestLm = hLm;
        progress = true;
      }
      if (progress) {
        priority[FF_PREFERRED] -= BOOST;
        priority[LM_PREFERRED] -= BOOST;
      }
      current = id;
      currentFf = hFf;
      currentLm = hLm;
      return true;
    }
  }

  /** The non-empty list with the lowest priority count (ties to the first), null when all are empty. */
  private BucketOpenList nextList() {
    int chosen = -1;
    for (int i = 0; i < lists.length; i++) {
      if (!lists[i].isEmpty() && (chosen < 0 || priority[i] < priority[chosen])) {
        chosen = i;
      }
    }
    if (chosen < 0) {
      return null;
    }
    priority[chosen]++;
    return lists[chosen];
  }

  private void remember(int id, long[] reached) {
    if (id >= reachedLandmarks.length) {
      reachedLandmarks = java.util.Arrays.copyOf(reachedLandmarks, Math.max(id + 1, reachedLandmarks.length * 2));
    }
    reachedLandmarks[id] = reached;
  }

}
