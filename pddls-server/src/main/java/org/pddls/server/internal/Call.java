package org.pddls.server.internal;

import java.time.Duration;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * One request's limits while a worker runs it: its deadline and whether its client gave up. The worker
 * thread is interrupted on cancellation only while {@link #interruptible()} (an external planner's wait),
 * never while the reasoner runs: HermiT's state must not be left half-updated.
 */
public final class Call {

  private final long deadlineNanos;
  private final Duration limit;
  private final AtomicBoolean cancelled = new AtomicBoolean();
  private volatile Thread interruptible;

  Call(Duration limit) {
    this.limit = limit;
    this.deadlineNanos = System.nanoTime() + limit.toNanos();
  }

  Duration limit() {
    return limit;
  }

  /** What is left of the limit, at least one millisecond. */
  Duration remaining() {
    long left = deadlineNanos - System.nanoTime();
    return Duration.ofNanos(Math.max(left, 1_000_000));
  }

  boolean expired() {
    return System.nanoTime() >= deadlineNanos;
  }

  boolean cancelled() {
    return cancelled.get();
  }

  /** Marks the call cancelled; interrupts its planner wait if one is running. */
  void cancel() {
    cancelled.set(true);
    Thread t = interruptible;
    if (t != null) {
      t.interrupt();
    }
  }

  /** Runs {@code body} on the current thread, interruptible by {@link #cancel()}. */
  <T> T interruptibly(java.util.function.Supplier<T> body) {
    interruptible = Thread.currentThread();
    try {
      if (cancelled.get()) {
        Thread.currentThread().interrupt();
      }
      return body.get();
    } finally {
      interruptible = null;
      Thread.interrupted();
    }
  }
}
