package org.pddls.reasoning.cp.internal;

import java.time.Duration;
import org.topbraid.jenax.progress.ProgressMonitor;

/**
 * Bounds a TopBraid run in time: TopBraid polls {@link #isCanceled()} between rules and focus nodes, so a run
 * stops at the next check after the deadline; {@link DeadlineGraph} asks it too, so that one long SPARQL
 * query inside a rule stops as well.
 */
final class DeadlineMonitor implements ProgressMonitor {

  private final Duration timeout;
  private final long deadlineNanos;
  private volatile boolean canceled;

  DeadlineMonitor(Duration timeout) {
    this.timeout = timeout;
    this.deadlineNanos = System.nanoTime() + timeout.toNanos();
  }

  Duration timeout() {
    return timeout;
  }

  boolean expired() {
    return canceled;
  }

  @Override
  public boolean isCanceled() {
    if (!canceled && System.nanoTime() - deadlineNanos > 0) {
      canceled = true;
    }
    return canceled;
  }

  @Override
  public void setCanceled(boolean value) {
    canceled = value;
  }

  @Override
  public void beginTask(String label, int totalWork) {}

  @Override
  public void done() {}

  @Override
  public void setTaskName(String value) {}

  @Override
  public void subTask(String label) {}

  @Override
  public void worked(int amount) {}
}
