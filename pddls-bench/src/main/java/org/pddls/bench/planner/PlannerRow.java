package org.pddls.bench.planner;

/** One problem of the benchmark: our embedded planner's attempt beside Fast Downward's. */
record PlannerRow(String name, Attempt ours, Attempt fd) {

  boolean bothSolved() {
    return ours.solved() && fd.solved();
  }

  /** Our time over Fast Downward's; only meaningful when {@link #bothSolved()}. */
  double timeRatio() {
    return ours.nanos() / fd.nanos();
  }

  double lengthRatio() {
    return (double) ours.length() / fd.length();
  }

  int invalidPlans() {
    return (ours.status() == Attempt.Status.INVALID ? 1 : 0) + (fd.status() == Attempt.Status.INVALID ? 1 : 0);
  }
}
