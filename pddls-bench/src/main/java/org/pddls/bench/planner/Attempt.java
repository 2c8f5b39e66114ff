package org.pddls.bench.planner;

import java.util.Objects;
import org.pddls.planner.PlanningStatistics;

/**
 * One planner's answer on one problem, after VAL (and our validator) looked at its plan.
 *
 * @param nanos wall time of the attempt (ours: parse + plan in this JVM; Fast Downward: its process)
 * @param length plan steps, -1 without a plan
 * @param cost the plan's cost as our validator computes it ({@code total-cost}, else steps), NaN without
 * @param val VAL's verdict on the plan
 * @param own our validator's verdict on the plan
 * @param note why there is no plan, or what VAL/our validator said against it; empty otherwise
 * @param statistics the planner's own figures (expansions, search time); {@link PlanningStatistics#NONE} when
 *     it reported none
 */
record Attempt(Status status, double nanos, int length, double cost, Verdict val, Verdict own, String note,
    PlanningStatistics statistics) {

  /** What came of the attempt. Only {@link #SOLVED} counts as coverage. */
  enum Status {
    /** A plan that VAL accepts. */
    SOLVED,
    /** A plan that VAL rejects: never counted as solved. */
    INVALID,
    /** A plan VAL gave no verdict on (it cannot read the task): neither solved nor invalid. */
    UNCHECKED,
    TIMEOUT,
    MEMORY,
    /** The planner proved there is no plan. */
    UNSOLVABLE,
    /** The planner gave up without proof. */
    NO_PLAN,
    /** The planner refused the input (a feature it does not plan). */
    UNSUPPORTED,
    /** The planner failed (an exception, a crash). */
    ERROR
  }

  /** A validator's verdict; {@link #NONE} when there was no plan to check. */
  enum Verdict {
    VALID, REJECTED, NONE, UNKNOWN;

    String cell() {
      return switch (this) {
        case VALID -> "ok";
        case REJECTED -> "BAD";
        case NONE -> "-";
        case UNKNOWN -> "?";
      };
    }
  }

  Attempt {
    Objects.requireNonNull(status, "status");
    Objects.requireNonNull(val, "val");
    Objects.requireNonNull(own, "own");
    note = note == null ? "" : note;
    statistics = statistics == null ? PlanningStatistics.NONE : statistics;
  }

  Attempt(Status status, double nanos, int length, double cost, Verdict val, Verdict own, String note) {
    this(status, nanos, length, cost, val, own, note, PlanningStatistics.NONE);
  }

  static Attempt failed(Status status, double nanos, String note) {
    return failed(status, nanos, note, PlanningStatistics.NONE);
  }

  static Attempt failed(Status status, double nanos, String note, PlanningStatistics statistics) {
    return new Attempt(status, nanos, -1, Double.NaN, Verdict.NONE, Verdict.NONE, note, statistics);
  }

  boolean solved() {
    return status == Status.SOLVED;
  }
}
