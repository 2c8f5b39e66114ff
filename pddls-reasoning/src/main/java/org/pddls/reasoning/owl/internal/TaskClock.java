package org.pddls.reasoning.owl.internal;

import java.time.Duration;
import org.pddls.core.diag.Deadline;
import org.pddls.core.diag.StageClock;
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

  private final StageClock clock;

  private TaskClock(String task, ReasonerSettings settings) {
    Duration bound = settings.taskTimeout();
    this.clock = StageClock.of(Deadline.after(bound), INTERVAL,
        () -> Watchdog.timedOut(task, Watchdog.stated(settings, bound)));
  }

  /** The task {@code task}, starting now, bounded as a watchdog task is ({@link ReasonerSettings#taskTimeout()}). */
  public static TaskClock start(String task, ReasonerSettings settings) {
    return new TaskClock(task, settings);
  }

  /** One step of the task's loop: throws the timeout error once the bound has passed. */
  public void tick() {
    clock.tick();
  }

  @Override
  public void run() {
    tick();
  }
}
