package org.pddls.planner.internal.ground;

import java.util.List;
import org.pddls.planner.internal.task.GroundTask;

/**
 * What the grounder hands the search: the ground task and the goal literals (as written in the problem,
 * e.g. {@code "(inserted SquarePillar_3 SquareHole_6)"}) that relaxed reachability proves unreachable.
 * When {@code unreachableGoals} is not empty the problem has no plan and the task is only consistent.
 */
public record Grounding(GroundTask task, List<String> unreachableGoals) {
  public Grounding {
    java.util.Objects.requireNonNull(task, "task");
    unreachableGoals = List.copyOf(unreachableGoals);
  }

  public boolean provenUnsolvable() {
    return !unreachableGoals.isEmpty();
  }
}
