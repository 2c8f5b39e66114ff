package org.pddls.planner.internal.search;

import java.util.function.Consumer;
import org.pddls.planner.PlannerSettings;
import org.pddls.planner.PlanningResult.NoPlanReason;
import org.pddls.planner.internal.Deadline;
import org.pddls.planner.internal.task.GroundTask;

/**
 * The embedded planner's heuristic search over a ground task: {@code GREEDY} is lazy greedy
 * best-first search with h_FF and helpful actions, {@code LAMA} lama-first's lazy greedy search with h_FF and
 * landmark counts, {@code WEIGHTED_ASTAR} eager weighted A* with h_FF,
 * {@code ASTAR} eager A* with the admissible h_max (optimal cost). Every search is complete: when it
 * runs out of states it has proved that no plan exists. With {@link PlannerSettings#anytime()}, the
 * first plan is improved as LAMA does ({@link #ANYTIME_WEIGHTS}).
 */
public final class Search {

  /** The weights of the anytime restarts of weighted A*, as LAMA's; the last repeats while it improves. */
  static final double[] ANYTIME_WEIGHTS = {5, 3, 2, 1};

  private Search() {}

  public static SearchResult run(GroundTask task, PlannerSettings settings) {
    return run(task, settings, Deadline.after(settings.timeout()));
  }

  /** Searches until a plan, a proof, {@code deadline} or the state limit; the settings' timeout is not read. */
  public static SearchResult run(GroundTask task, PlannerSettings settings, Deadline deadline) {
    return run(task, settings, deadline, found -> { });
  }

  /**
   * As {@link #run(GroundTask, PlannerSettings, Deadline)}; an anytime search hands each better plan to
   * {@code better} as it finds it (the first one included) and answers the best, with the expansions of
   * all its searches.
   */
  public static SearchResult run(GroundTask task, PlannerSettings settings, Deadline deadline,
      Consumer<SearchResult.Found> better) {
    CompiledTask compiled = new CompiledTask(task);
    RelaxedTask relaxed = new RelaxedTask(compiled);
    SearchResult first = once(compiled, relaxed, settings, deadline, settings.search(), Double.POSITIVE_INFINITY, 0);
    if (!settings.anytime() || !(first instanceof SearchResult.Found found)) {
      return first;
    }
    better.accept(found);
    SearchResult.Found best = found;
    long expanded = found.expanded();
    long evaluated = found.evaluated();
    long generated = found.generated();
    for (int i = 0; i < ANYTIME_WEIGHTS.length && !deadline.passed(); i++) {
      SearchResult next = once(compiled, relaxed, settings, deadline, null, best.cost(), ANYTIME_WEIGHTS[i]);
      expanded += next.expanded();
      evaluated += next.evaluated();
      generated += next.generated();
      if (!(next instanceof SearchResult.Found improved)) {
        // A limit, or the proof that no plan costs less than the best: either way nothing better comes.
        break;
      }
      best = improved;
      better.accept(improved);
      if (i == ANYTIME_WEIGHTS.length - 1) {
        i--; // weight 1 again, under the new bound
      }
    }
    return new SearchResult.Found(best.actions(), best.cost(), expanded, evaluated, generated);
  }

  /** One search: {@code algorithm}, or (null) weighted A* with {@code weight} pruning g ≥ {@code bound}. */
  private static SearchResult once(CompiledTask compiled, RelaxedTask relaxed, PlannerSettings settings,
      Deadline deadline, org.pddls.planner.SearchAlgorithm algorithm, double bound, double weight) {
    SearchSpace space = new SearchSpace(compiled, deadline, settings.maxStates(), settings.maxMemory());
    try {
      if (algorithm == null) {
        return new EagerSearch(space, new FfHeuristic(relaxed, CostType.NORMAL), weight, bound).run();
      }
      return switch (algorithm) {
        // Greedy search counts actions, not their costs, as lama-first does: cost-sensitive h_FF
        // (cost + 1) lost barman-1 (timeout after 60 s, solved in 2 s counting actions), the well-known
        // LAMA 2011 finding. Plans still report their real cost; weighted A* and A* use the costs.
        case GREEDY -> new LazyGreedySearch(space, new FfHeuristic(relaxed, CostType.ONE)).run();
        case LAMA -> new LamaSearch(space, new FfHeuristic(relaxed, CostType.ONE), new LandmarkCountHeuristic(
            relaxed, LandmarkGraph.build(relaxed, compiled.initialWords, deadline))).run();
        case WEIGHTED_ASTAR -> new EagerSearch(space, new FfHeuristic(relaxed, CostType.NORMAL), settings.weight()).run();
        case ASTAR -> new EagerSearch(space, new MaxHeuristic(relaxed, CostType.NORMAL), 1.0).run();
      };
    } catch (OutOfMemoryError e) {
      // The arenas grow by doubling; when the JVM cannot give the next block, the memory limit is
      // reached in fact even if maxStates is not. The arenas are garbage once we return.
      return space.failed(NoPlanReason.MEMORY_LIMIT,
          "the JVM ran out of memory after storing " + space.registry.size() + " states");
    }
  }
}
