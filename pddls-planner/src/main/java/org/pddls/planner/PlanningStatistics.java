package org.pddls.planner;

import java.time.Duration;
import java.util.Objects;

/**
 * Figures of one planning run. Counts a planner does not report are -1 (an external planner reports
 * only its wall time).
 */
public record PlanningStatistics(
    Duration grounding, Duration search, int facts, int groundActions, long expanded, long evaluated,
    long generated) {

  public static final PlanningStatistics NONE =
      new PlanningStatistics(Duration.ZERO, Duration.ZERO, -1, -1, -1, -1, -1);

  public PlanningStatistics {
    Objects.requireNonNull(grounding, "grounding");
    Objects.requireNonNull(search, "search");
  }

  public static PlanningStatistics wallTime(Duration wall) {
    return new PlanningStatistics(Duration.ZERO, wall, -1, -1, -1, -1, -1);
  }
}
