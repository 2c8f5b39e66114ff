package org.pddls.bench.planner;

import java.util.List;
import java.util.OptionalDouble;
import org.pddls.bench.Samples;

/**
 * The planner's figures, computed from the rows: coverage of both planners, the time and plan-length
 * ratios over the problems both solved, invalid plans, and the problems only one of them solved.
 *
 * @param coverageRatio our coverage over Fast Downward's (empty when Fast Downward solved nothing)
 * @param medianTimeRatio median of ours/FD time over the problems both solved
 * @param geomeanTimeRatio geometric mean of the same ratios (less swayed by which problem is the middle one)
 * @param medianLengthRatio median of ours/FD plan length over the problems both solved with non-empty plans
 * @param meanLengthRatio the arithmetic mean of the same ratios
 * @param unchecked problems with a plan VAL gave no verdict on (neither coverage nor invalid)
 * @param slowFdSolved the problems both solved where Fast Downward needed at least {@link #SLOW_FD_NANOS}
 * @param medianTimeRatioSlowFd median of ours/FD time over those
 */
record PlannerSummary(int problems, int oursSolved, int fdSolved, OptionalDouble coverageRatio,
    int bothSolved, OptionalDouble medianTimeRatio, OptionalDouble geomeanTimeRatio,
    OptionalDouble medianLengthRatio, OptionalDouble meanLengthRatio, int oursInvalid, int fdInvalid, List<String> onlyOurs,
    List<String> onlyFd, List<String> unchecked, int slowFdSolved, OptionalDouble medianTimeRatioSlowFd) {

  /** Where Fast Downward needs a second or more, its start-up no longer dominates the time ratio. */
  static final double SLOW_FD_NANOS = 1e9;

  /** The targets: coverage at least 90 % of Fast Downward's, median time at most 3x, no invalid plan. */
  static final double COVERAGE_TARGET = 0.90;
  static final double TIME_RATIO_TARGET = 3.0;

  PlannerSummary {
    onlyOurs = List.copyOf(onlyOurs);
    onlyFd = List.copyOf(onlyFd);
    unchecked = List.copyOf(unchecked);
  }

  static PlannerSummary of(List<PlannerRow> rows) {
    int ours = (int) rows.stream().filter(r -> r.ours().solved()).count();
    int fd = (int) rows.stream().filter(r -> r.fd().solved()).count();
    List<PlannerRow> both = rows.stream().filter(PlannerRow::bothSolved).toList();
    double[] time = both.stream().mapToDouble(PlannerRow::timeRatio).toArray();
    double[] slowTime = both.stream().filter(r -> r.fd().nanos() >= SLOW_FD_NANOS).mapToDouble(PlannerRow::timeRatio)
        .toArray();
    double[] length = both.stream().filter(r -> r.fd().length() > 0).mapToDouble(PlannerRow::lengthRatio)
        .toArray();
    return new PlannerSummary(rows.size(), ours, fd,
        fd == 0 ? OptionalDouble.empty() : OptionalDouble.of((double) ours / fd), both.size(),
        median(time), geomean(time), median(length), mean(length),
        (int) rows.stream().filter(r -> r.ours().status() == Attempt.Status.INVALID).count(),
        (int) rows.stream().filter(r -> r.fd().status() == Attempt.Status.INVALID).count(),
        rows.stream().filter(r -> r.ours().solved() && !r.fd().solved()).map(PlannerRow::name).toList(),
        rows.stream().filter(r -> !r.ours().solved() && r.fd().solved()).map(PlannerRow::name).toList(),
        rows.stream().filter(r -> r.ours().status() == Attempt.Status.UNCHECKED
            || r.fd().status() == Attempt.Status.UNCHECKED).map(PlannerRow::name).toList(),
        slowTime.length, median(slowTime));
  }

  int invalidPlans() {
    return oursInvalid + fdInvalid;
  }

  boolean coverageMet() {
    return coverageRatio.isPresent() && coverageRatio.getAsDouble() >= COVERAGE_TARGET;
  }

  boolean timeMet() {
    return medianTimeRatio.isPresent() && medianTimeRatio.getAsDouble() <= TIME_RATIO_TARGET;
  }

  /** Non-zero when any plan, ours or Fast Downward's, is invalid: the one target that fails the run. */
  int exitCode() {
    return invalidPlans() == 0 ? 0 : 1;
  }

  static OptionalDouble mean(double[] values) {
    return values.length == 0 ? OptionalDouble.empty() : java.util.Arrays.stream(values).average();
  }

  static OptionalDouble median(double[] values) {
    return values.length == 0 ? OptionalDouble.empty() : OptionalDouble.of(new Samples(values).median());
  }

  static OptionalDouble geomean(double[] values) {
    if (values.length == 0) {
      return OptionalDouble.empty();
    }
    double logs = 0;
    for (double v : values) {
      logs += Math.log(v);
    }
    return OptionalDouble.of(Math.exp(logs / values.length));
  }
}
