package org.pddls.planner.external.internal;

import java.nio.file.Path;
import java.time.Duration;

/**
 * How a planner process ended: its exit code (meaningless when {@code timedOut} or
 * {@code outputExceeded}), whether it was killed at the time limit or for writing more than its output
 * limit, the wall time, and the files its stdout and stderr went to.
 */
public record ProcessOutcome(int exitCode, boolean timedOut, boolean outputExceeded, Duration wallTime, Path stdout,
    Path stderr) {

  /** The last lines of stdout and stderr, for error messages. */
  public String outputTail() {
    return OutputTail.describe(stdout, stderr);
  }
}
