package org.pddls.reasoning.owl.internal;

import java.time.Duration;
import org.pddls.reasoning.owl.ReasonerSettings;

/**
 * The bound of one task run on the caller's own thread, for work over the caller's Jena graphs (which a
 * {@link Watchdog} thread left running past the deadline must not go on reading) and for the structural
 * closure, which needs no OWL API: its loops {@link #tick()},
 * and the clock is read every {@value #INTERVAL} ticks. Past the bound, the same timeout error as a watchdog
 * task's. Not thread-safe: one per task.
 */
public final class TaskClock implements Runnable {

  static final int INTERVAL = 1024;

  private final String task;
  private final ReasonerSettings settings;
  private final Duration bound;
  private final long end;
  private int untilClock = INTERVAL;

  private TaskClock(String task, ReasonerSettings settings) {
    this.task = task;
    this.settings = settings;
    this.bound = settings.taskTimeout();
    this.end = System.nanoTime() + bound.toNanos();
  }

  /** The task {@code task}, starting now, bounded as a watchdog task is ({@link ReasonerSettings#taskTimeout()}). */
  public static TaskClock start(String task, ReasonerSettings settings) {
    return new TaskClock(task, settings);
  }

  /** One step of the task's loop: throws the timeout error once the bound has passed. */
  public void tick() {
    if (--untilClock <= 0) {
      untilClock = INTERVAL;
      if (System.nanoTime() - end > 0) {
        throw Watchdog.timedOut(task, Watchdog.stated(settings, bound));
      }
    }
  }

  @Override
  public void run() {
    tick();
  }
}
