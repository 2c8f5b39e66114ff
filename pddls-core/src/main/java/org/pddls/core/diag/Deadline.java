package org.pddls.core.diag;

import java.time.Duration;
import java.util.Objects;

/**
 * One point in time by which a whole run (a command, a resolution) must answer: every stage bounds its own
 * work by what is {@link #remaining()} (reading input, reasoning, rules, planning, writing), so that the run
 * ends shortly after the deadline however its time was spent. Immutable; {@link #NONE} never expires.
 */
public final class Deadline {

  /** A deadline that never expires: stages are bounded by their own timeouts only. */
  public static final Deadline NONE = new Deadline(Long.MAX_VALUE, null);

  private static final Duration SHORTEST = Duration.ofMillis(1);

  private final long atNanos;
  private final Duration budget;

  private Deadline(long atNanos, Duration budget) {
    this.atNanos = atNanos;
    this.budget = budget;
  }

  /** The deadline {@code budget} from now. */
  public static Deadline after(Duration budget) {
    Objects.requireNonNull(budget, "budget");
    if (budget.isNegative() || budget.isZero()) {
      throw new IllegalArgumentException("budget must be positive: " + budget);
    }
    long now = System.nanoTime();
    long nanos = budget.compareTo(Duration.ofDays(365 * 100)) > 0 ? Long.MAX_VALUE / 2 : budget.toNanos();
    return new Deadline(now + nanos, budget);
  }

  /** Whether this deadline can expire. */
  public boolean isBounded() {
    return budget != null;
  }

  /** The time it was made with, for messages ("within 5 s"); null for {@link #NONE}. */
  public Duration budget() {
    return budget;
  }

  public boolean expired() {
    return budget != null && System.nanoTime() - atNanos >= 0;
  }

  /** What is left, at least zero; {@link Duration#ZERO} once expired. Unbounded: a very long time. */
  public Duration remaining() {
    if (budget == null) {
      return Duration.ofNanos(Long.MAX_VALUE);
    }
    long left = atNanos - System.nanoTime();
    return left <= 0 ? Duration.ZERO : Duration.ofNanos(left);
  }

  /** Whichever of this deadline and {@code other} comes first; this one when they come together. */
  public Deadline earlier(Deadline other) {
    return other.remaining().compareTo(remaining()) < 0 ? other : this;
  }

  /**
   * A stage's own timeout cut to what is left, never below one millisecond (a timeout of zero means "none"
   * to several libraries).
   */
  public Duration bound(Duration timeout) {
    Duration left = remaining();
    Duration b = timeout.compareTo(left) <= 0 ? timeout : left;
    return b.compareTo(SHORTEST) < 0 ? SHORTEST : b;
  }
}
