package org.pddls.planner.internal;

import java.time.Duration;
import java.util.function.BooleanSupplier;

/**
 * The moment one planning call must answer by, shared by its stages (grounding, search) so that the
 * time limit is one limit for the whole call. {@link #check()} is cheap enough for inner loops: it reads
 * the clock only every {@value #INTERVAL} calls. A call's cancellation signal is read with the clock: a
 * cancelled call's deadline has passed, so every stage that stops at its deadline stops on cancellation
 * too, and {@link #cancelled()} tells the two apart afterwards. Not thread-safe: one per call, used by its
 * thread (the signal may be set from any thread).
 */
public final class Deadline {

  /** How many {@link #check()} calls pass between two looks at the clock. */
  static final int INTERVAL = 1024;

  private static final BooleanSupplier NEVER = () -> false;

  private final long at;
  private final BooleanSupplier cancellation;
  private int untilClock = INTERVAL;

  private Deadline(long at, BooleanSupplier cancellation) {
    this.at = at;
    this.cancellation = cancellation;
  }

  /** {@code timeout} from now. */
  public static Deadline after(Duration timeout) {
    return after(timeout, NEVER);
  }

  /** {@code timeout} from now, or as soon as {@code cancelled} says true. */
  public static Deadline after(Duration timeout, BooleanSupplier cancelled) {
    long now = System.nanoTime();
    long nanos = timeout.toNanos();
    return new Deadline(nanos > Long.MAX_VALUE - now ? Long.MAX_VALUE : now + nanos, cancelled);
  }

  /** A deadline that never passes in practice (about 292 years). */
  public static Deadline none() {
    return after(Duration.ofNanos(Long.MAX_VALUE));
  }

  /** The earlier of this deadline and {@code slice} from now, with this one's cancellation: a stage's share. */
  public Deadline within(Duration slice) {
    Deadline share = after(slice, cancellation);
    return share.at - at < 0 ? share : new Deadline(at, cancellation);
  }

  /** Whether the deadline has passed or the call was cancelled, reading the clock now. */
  public boolean passed() {
    return System.nanoTime() - at > 0 || cancellation.getAsBoolean();
  }

  /** Whether the call was cancelled (then {@link #passed()} is true whatever the clock says). */
  public boolean cancelled() {
    return cancellation.getAsBoolean();
  }

  /** The time left, zero once passed. */
  public Duration remaining() {
    long left = at - System.nanoTime();
    return left > 0 ? Duration.ofNanos(left) : Duration.ZERO;
  }

  /** Throws {@link Exceeded} once the deadline has passed (or on cancellation); reads the clock every few calls only. */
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
