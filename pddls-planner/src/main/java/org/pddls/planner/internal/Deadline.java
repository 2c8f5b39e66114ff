package org.pddls.planner.internal;

import java.time.Duration;

/**
 * The moment one planning call must answer by, shared by its stages (grounding, search) so that the
 * time limit is one limit for the whole call. {@link #check()} is cheap enough for inner loops: it reads
 * the clock only every {@value #INTERVAL} calls. Not thread-safe: one per call, used by its thread.
 */
public final class Deadline {

  /** How many {@link #check()} calls pass between two looks at the clock. */
  static final int INTERVAL = 1024;

  private final long at;
  private int untilClock = INTERVAL;

  private Deadline(long at) {
    this.at = at;
  }

  /** {@code timeout} from now. */
  public static Deadline after(Duration timeout) {
    long now = System.nanoTime();
    long nanos = timeout.toNanos();
    return new Deadline(nanos > Long.MAX_VALUE - now ? Long.MAX_VALUE : now + nanos);
  }

  /** A deadline that never passes in practice (about 292 years). */
  public static Deadline none() {
    return after(Duration.ofNanos(Long.MAX_VALUE));
  }

  /** Whether the deadline has passed, reading the clock now. */
  public boolean passed() {
    return System.nanoTime() - at > 0;
  }

  /** The time left, zero once passed. */
  public Duration remaining() {
    long left = at - System.nanoTime();
    return left > 0 ? Duration.ofNanos(left) : Duration.ZERO;
  }

  /** Throws {@link Exceeded} once the deadline has passed; reads the clock every few calls only. */
  public void check() {
    if (--untilClock <= 0) {
      untilClock = INTERVAL;
      if (passed()) {
        throw new Exceeded();
      }
    }
  }

  /** Thrown by {@link #check()}: the stage stops where it is; its caller answers "time limit". */
  public static final class Exceeded extends RuntimeException {
    private static final long serialVersionUID = 1L;

    Exceeded() {
      super("the time limit passed", null, false, false);
    }
  }
}
