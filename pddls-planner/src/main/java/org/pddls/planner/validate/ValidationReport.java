package org.pddls.planner.validate;

import java.util.Objects;
import java.util.Optional;
import java.util.OptionalDouble;
import org.pddls.core.plan.PlanText;

/**
 * The verdict on one plan. Immutable.
 *
 * @param failure the first failure, empty when the plan is valid
 * @param appliedSteps how many steps were applied before the failure (all of them for a valid plan or
 *     one that misses the goal)
 * @param cost the plan's cost over the applied steps: the final value of {@code (total-cost)} when the
 *     domain declares that function (0 when {@code :init} gives it no value, as VAL and Fast Downward
 *     assume), otherwise the number of applied steps (unit cost)
 * @param metricValue the problem's {@code :metric} expression in the final state, when the problem has
 *     one and the plan is valid ({@code total-time} counts one per step)
 */
public record ValidationReport(
    Optional<ValidationFailure> failure, int appliedSteps, double cost, OptionalDouble metricValue) {

  public ValidationReport {
    Objects.requireNonNull(failure, "failure");
    Objects.requireNonNull(metricValue, "metricValue");
  }

  public boolean valid() {
    return failure.isEmpty();
  }

  /** The failure's description, or {@code plan valid (N steps, cost C)}. */
  public String describe() {
    if (failure.isPresent()) {
      return failure.get().describe();
    }
    StringBuilder text = new StringBuilder("plan valid (").append(appliedSteps)
        .append(appliedSteps == 1 ? " step, cost " : " steps, cost ").append(PlanText.formatNumber(cost));
    metricValue.ifPresent(value -> text.append(", metric ").append(PlanText.formatNumber(value)));
    return text.append(')').toString();
  }
}
