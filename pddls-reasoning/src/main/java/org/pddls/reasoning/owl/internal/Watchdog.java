package org.pddls.reasoning.owl.internal;

import java.time.Duration;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.FutureTask;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import org.pddls.core.diag.CallDeadline;
import org.pddls.core.diag.Deadline;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.internal.DeepStack;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.pddls.reasoning.owl.ReasoningTimeoutException;
import org.semanticweb.owlapi.reasoner.ReasonerInterruptedException;
import org.semanticweb.owlapi.reasoner.TimeOutException;

/**
 * Runs the reasoning tasks over one ontology, one at a time, each on its own thread, and gives up on a task
 * after its timeout: HermiT is interrupted (its {@code interrupt()} and the thread's), and the caller gets a
 * {@link ReasoningTimeoutException} naming the task. HermiT's own timeout ({@code individualTaskTimeout})
 * ends in the same exception.
 *
 * <p>The caller does not wait for a task that ignores the interrupt (the OWL API's RDF mapping and axiom
 * indexes, HermiT's loading): it is left to finish on its own, and the next task of the same watchdog first
 * waits for it, within that task's own timeout. The left task is interrupted again every
 * {@value #REPEAT_MILLIS} ms until it ends: HermiT forgets an interrupt that comes between its reasoning
 * tasks (its flush, then the tableau's start clears the flag), so one interrupt in a flush would let the
 * following satisfiability check run to its end. So the ontology, its manager and the reasoner are never used
 * by two threads at once, and a call returns by its deadline however long the abandoned work runs on.
 */
final class Watchdog {
  /** How long an interrupted task is given to stop before the caller leaves it. */
  private static final long GRACE_MILLIS = 250;

  /** How often a task left running is interrupted again. */
  static final long REPEAT_MILLIS = 100;

  /** The thread of a task left running after its timeout; null when none is. */
  private Thread straggler;

  Watchdog() {}

  /**
   * One task bounded by the settings' timeout cut to the deadline ({@link ReasonerSettings#taskTimeout()});
   * when the deadline cut it, the message names the whole run's budget, the time the caller gave.
   */
  <T> T run(String task, ReasonerSettings settings, Runnable interrupt, Callable<T> work) {
    Duration bound = settings.taskTimeout();
    try {
      return run(task, bound, interrupt, work);
    } catch (ReasoningTimeoutException e) {
      throw timedOut(task, stated(settings, bound));
    }
  }

  /** Waits for a task left running by an earlier timeout, within the settings' bound, before the caller's own work. */
  void settle(String task, ReasonerSettings settings) {
    Duration bound = settings.taskTimeout();
    if (!awaitStraggler(bound)) {
      throw timedOut(task, stated(settings, bound));
    }
  }

  synchronized <T> T run(String task, Duration timeout, Runnable interrupt, Callable<T> work) {
    long start = System.nanoTime();
    if (!awaitStraggler(timeout)) {
      throw timedOut(task, timeout);
    }
    Duration left = timeout.minusNanos(System.nanoTime() - start);
    FutureTask<T> future = new FutureTask<>(work);
    // A deep stack: HermiT and the OWL API recurse on nested class expressions.
    Thread worker = DeepStack.thread(future, "pddls-owl-" + task.replace(' ', '-'));
    worker.start();
    try {
      return future.get(Math.max(left.toMillis(), 1), TimeUnit.MILLISECONDS);
    } catch (TimeoutException e) {
      abandon(worker, interrupt);
      throw timedOut(task, timeout);
    } catch (ExecutionException e) {
      Throwable cause = e.getCause();
      if (cause instanceof TimeOutException || cause instanceof ReasonerInterruptedException) {
        throw timedOut(task, timeout);
      }
      if (cause instanceof StackOverflowError) {
        throw DeepStack.tooDeep("OWL reasoning (" + task + ")", "knowledge");
      }
      if (cause instanceof RuntimeException r) {
        throw r;
      }
      if (cause instanceof Error err) {
        throw err;
      }
      throw new IllegalStateException(cause);
    } catch (InterruptedException e) {
      abandon(worker, interrupt);
      Thread.currentThread().interrupt();
      throw timedOut(task, timeout);
    }
  }

  /**
   * Interrupts the task and gives it a moment to stop; one that does not is the straggler, and a daemon
   * interrupts it again until it ends.
   */
  private void abandon(Thread worker, Runnable interrupt) {
    interrupt.run();
    worker.interrupt();
    try {
      worker.join(GRACE_MILLIS);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
    }
    if (worker.isAlive()) {
      straggler = worker;
      Thread again = new Thread(() -> interruptUntilEnded(worker, interrupt), worker.getName() + "-stop");
      again.setDaemon(true);
      again.start();
    }
  }

  private static void interruptUntilEnded(Thread worker, Runnable interrupt) {
    try {
      while (worker.isAlive()) {
        interrupt.run();
        worker.interrupt();
        worker.join(REPEAT_MILLIS);
      }
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
    }
  }

  /** Whether no task is left running, after waiting at most {@code timeout} for it. */
  private synchronized boolean awaitStraggler(Duration timeout) {
    if (straggler == null) {
      return true;
    }
    try {
      straggler.join(Math.max(timeout.toMillis(), 1));
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      return false;
    }
    if (straggler.isAlive()) {
      return false;
    }
    straggler = null;
    return true;
  }

  /**
   * The time a task's error names: the budget of the deadline that cut its bound (the settings' or the
   * call's, the one that ends first), the time the caller gave; else the settings' timeout.
   */
  static Duration stated(ReasonerSettings settings, Duration bound) {
    if (bound.compareTo(settings.timeout()) >= 0) {
      return settings.timeout();
    }
    Deadline own = settings.deadline();
    Deadline call = CallDeadline.current();
    Deadline cut = own.earlier(call);
    return cut.isBounded() ? cut.budget() : settings.timeout();
  }

  static ReasoningTimeoutException timedOut(String task, Duration timeout) {
    return new ReasoningTimeoutException(
        Diagnostic.error(
            SourceSpan.NONE,
            "reasoning-timeout",
            "OWL reasoning (" + task + ") did not finish within " + timeout.toMillis() + " ms",
            "raise the timeout or simplify the ontology"));
  }
}
