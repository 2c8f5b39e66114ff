package org.pddls.planner.internal.search;

import java.util.function.Consumer;
import java.util.function.Supplier;
import org.pddls.planner.PlannerSettings;
import org.pddls.planner.PlanningResult.NoPlanReason;
import org.pddls.planner.internal.Deadline;

/**
 * LAMA 2011's anytime iterations after a first plan (Richter, Westphal and Helmert 2011): on a task with
 * action costs first one more lazy greedy search with cost-sensitive heuristics (cost + 1), then lazy
 * weighted A* with h_FF and landmark counts ({@link LamaSearch} with a weight) for the weights
 * {@link #WEIGHTS}, the last repeated while it improves; every search prunes the successors whose path
 * cost reaches the best plan's. On a unit-cost task the heuristics count actions, as the path cost does.
 * The relaxed task, the landmark graph and the heuristics are built once for all iterations.
 *
 * <p>Each plan found first loses its redundant steps ({@link ActionElimination}), which is sound and
 * cheap, and may make the bound of the next iteration tighter.
 *
 * <p>The iterations end at the deadline, at a memory limit, or when a weighted A* search runs out of
 * states under the bound: with reopening it is complete, so that proves no plan is cheaper than the best.
 * The greedy iteration does not reopen, so its running out proves nothing and the weighted ones follow.
 *
 * <p>Unlike LAMA, an iteration with a weight above 1 (and the greedy one) may use only the time left
 * divided by {@link #SLICE} when it starts; when it finds nothing by then the next weight follows. A high weight
 * under a tight bound can search for a long time where a lower one finds a cheaper plan at once: the
 * shortened first plan of depots 3 (32 steps) keeps w=5 busy for the whole limit, while w=2 and w=1 find
 * 31 and 29 in under a second.
 */
final class AnytimeSearch {

  /** The weights of the weighted A* iterations, as LAMA's; the last repeats while it improves. */
  static final double[] WEIGHTS = {5, 3, 2, 1};

  /** An iteration with a weight above 1 may use the time left divided by this. */
  static final int SLICE = 4;

  private final CompiledTask task;
  private final PlannerSettings settings;
  private final Deadline deadline;
  private final FfHeuristic ff;
  private final LandmarkCountHeuristic landmarks;
  private final ActionElimination elimination;
  private final boolean unitCost;
  private long expanded;
  private long evaluated;
  private long generated;

  /** {@code graph} gives the landmark graph, built at most once (the first search may have built it). */
  AnytimeSearch(CompiledTask task, RelaxedTask relaxed, Supplier<LandmarkGraph> graph, PlannerSettings settings,
      Deadline deadline) {
    this.task = task;
    this.settings = settings;
    this.deadline = deadline;
    this.unitCost = UnitCost.of(task);
    CostType costType = unitCost ? CostType.ONE : CostType.PLUS_ONE;
    this.ff = new FfHeuristic(relaxed, costType);
    this.landmarks = new LandmarkCountHeuristic(relaxed, graph.get(), costType);
    this.elimination = new ActionElimination(task);
  }

  /**
   * Improves {@code first} until a limit or a proof, handing each better plan (the first one, shortened,
   * included) to {@code better}; the best plan, with the expansions of all searches, {@code first}'s too.
   */
  SearchResult.Found improve(SearchResult.Found first, Consumer<SearchResult.Found> better) {
    count(first);
    SearchResult.Found best = shortened(first);
    better.accept(best);
    int weighted = 0;
    boolean greedyDone = unitCost;
    while (!deadline.passed()) {
      double weight = greedyDone ? WEIGHTS[Math.min(weighted, WEIGHTS.length - 1)] : Double.POSITIVE_INFINITY;
      boolean sliced = weight > 1;
      Deadline until = sliced ? deadline.within(deadline.remaining().dividedBy(SLICE)) : deadline;
      SearchResult next = once(weight, best.cost(), until);
      count(next);
      if (next instanceof SearchResult.Found improved) {
        best = shortened(improved);
        better.accept(best);
      } else if (!(next instanceof SearchResult.Failed failed)) {
        break;
      } else if (failed.reason() == NoPlanReason.TIME_LIMIT && sliced && !deadline.passed()) {
        // its share is spent: the next weight
      } else if (failed.reason() != NoPlanReason.UNSOLVABLE || greedyDone) {
        break; // a limit, or weighted A* proved that nothing is cheaper than the best
      }
      if (greedyDone) {
        weighted++;
      }
      greedyDone = true;
    }
    return new SearchResult.Found(best.actions(), best.cost(), expanded, evaluated, generated);
  }

  private SearchResult once(double weight, double bound, Deadline until) {
    SearchSpace space = new SearchSpace(task, until, settings.maxStates(), settings.maxMemory());
    return Search.guarded(space, () -> new LamaSearch(space, ff, landmarks, weight, bound).run());
  }

  /** The plan without its redundant steps; the plan itself when it has none. */
  private SearchResult.Found shortened(SearchResult.Found found) {
    int[] actions = elimination.shorten(found.actions(), deadline);
    if (actions.length == found.actions().length) {
      return found;
    }
    return new SearchResult.Found(actions, elimination.cost(actions), found.expanded(), found.evaluated(),
        found.generated());
  }

  private void count(SearchResult result) {
    expanded += result.expanded();
    evaluated += result.evaluated();
    generated += result.generated();
  }
}
