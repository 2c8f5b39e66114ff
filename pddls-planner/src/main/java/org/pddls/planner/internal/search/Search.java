package org.pddls.planner.internal.search;

import java.util.function.Consumer;
import java.util.function.Supplier;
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
 * first plan is improved as LAMA 2011 does ({@link AnytimeSearch}).
 */
public final class Search {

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
    LandmarkGraph[] graph = new LandmarkGraph[1];
    Supplier<LandmarkGraph> landmarks = () -> {
      if (graph[0] == null) {
        graph[0] = LandmarkGraph.build(relaxed, compiled.initialWords, deadline);
      }
      return graph[0];
    };
    SearchResult first = once(compiled, relaxed, landmarks, settings, deadline, settings.search());
    if (!settings.anytime() || !(first instanceof SearchResult.Found found)) {
      return first;
    }
    return new AnytimeSearch(compiled, relaxed, landmarks, settings, deadline).improve(found, better);
  }

  private static SearchResult once(CompiledTask compiled, RelaxedTask relaxed, Supplier<LandmarkGraph> landmarks,
      PlannerSettings settings, Deadline deadline, org.pddls.planner.SearchAlgorithm algorithm) {
    SearchSpace space = new SearchSpace(compiled, deadline, settings.maxStates(), settings.maxMemory());
    return guarded(space, () -> switch (algorithm) {
        // Greedy search counts actions, not their costs, as lama-first does: cost-sensitive h_FF
        // (cost + 1) lost barman-1 (timeout after 60 s, solved in 2 s counting actions), the well-known
        // LAMA 2011 finding. Plans still report their real cost; weighted A* and A* use the costs.
        case GREEDY -> new LazyGreedySearch(space, new FfHeuristic(relaxed, CostType.ONE)).run();
        case LAMA -> new LamaSearch(space, new FfHeuristic(relaxed, CostType.ONE),
            new LandmarkCountHeuristic(relaxed, landmarks.get())).run();
        case WEIGHTED_ASTAR -> new EagerSearch(space, new FfHeuristic(relaxed, CostType.NORMAL), settings.weight()).run();
        case ASTAR -> new EagerSearch(space, new MaxHeuristic(relaxed, CostType.NORMAL), 1.0).run();
      });
  }

  /** Runs the search over {@code space}; a JVM out of memory is its memory limit. */
  static SearchResult guarded(SearchSpace space, Supplier<SearchResult> search) {
    try {
      return search.get();
    } catch (OutOfMemoryError e) {
      // The arenas grow by doubling; when the JVM cannot give the next block, the memory limit is
      // reached in fact even if maxStates is not. The arenas are garbage once we return.
      return space.failed(NoPlanReason.MEMORY_LIMIT,
          "the JVM ran out of memory after storing " + space.registry.size() + " states");
    }
  }
}
