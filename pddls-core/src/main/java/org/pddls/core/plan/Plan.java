package org.pddls.core.plan;

import java.util.List;
import java.util.OptionalDouble;

/**
 * A sequential plan: its steps in order, and the cost a planner or validator reported for it, if any
 * (the metric's value for problems with {@code :action-costs} or a metric, else the number of steps).
 */
public record Plan(List<PlanStep> steps, OptionalDouble cost) {

  public Plan {
    steps = List.copyOf(steps);
    cost = cost == null ? OptionalDouble.empty() : cost;
  }

  public static Plan of(List<PlanStep> steps) {
    return new Plan(steps, OptionalDouble.empty());
  }

  public Plan withCost(double value) {
    return new Plan(steps, OptionalDouble.of(value));
  }

  public int length() {
    return steps.size();
  }
}
