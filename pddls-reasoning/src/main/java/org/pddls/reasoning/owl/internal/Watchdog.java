package org.pddls.reasoning.owl.internal;

import java.time.Duration;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.FutureTask;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.internal.DeepStack;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.pddls.reasoning.owl.ReasoningTimeoutException;
import org.semanticweb.owlapi.reasoner.ReasonerInterruptedException;
import org.semanticweb.owlapi.reasoner.TimeOutException;

/**
 * Runs one reasoning task on its own thread and gives up after the timeout: HermiT is interrupted (its
 * {@code interrupt()} and the thread's), and the caller gets a {@link ReasoningTimeoutException} naming the
 * task. HermiT's own timeout ({@code individualTaskTimeout}) ends in the same exception.
 */
final class Watchdog {
  private static final long GRACE_MILLIS = 2000;

  private Watchdog() {}

  /**
   * One task bounded by the settings' timeout cut to the deadline ({@link ReasonerSettings#taskTimeout()});
   * when the deadline cut it, the message names the whole run's budget, the time the caller gave.
   */
  static <T> T run(String task, ReasonerSettings settings, Runnable interrupt, Callable<T> work) {
    Duration bound = settings.taskTimeout();
    Duration stated = bound.compareTo(settings.timeout()) < 0 && settings.deadline().isBounded()
        ? settings.deadline().budget() : settings.timeout();
    try {
      return run(task, bound, interrupt, work);
    } catch (ReasoningTimeoutException e) {
      throw timedOut(task, stated);
    }
  }

  static <T> T run(String task, Duration timeout, Runnable interrupt, Callable<T> work) {
    FutureTask<T> future = new FutureTask<>(work);
    // A deep stack: HermiT and the OWL API recurse on nested class expressions.
    Thread worker = DeepStack.thread(future, "pddls-owl-" + task.replace(' ', '-'));
    worker.start();
    try {
      return future.get(timeout.toMillis(), TimeUnit.MILLISECONDS);
    } catch (TimeoutException e) {
      interrupt.run();
      worker.interrupt();
      try {
        future.get(GRACE_MILLIS, TimeUnit.MILLISECONDS);
      } catch (Exception ignored) {
        // it was interrupted; what it says now does not matter
      }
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
      interrupt.run();
      worker.interrupt();
      Thread.currentThread().interrupt();
      throw timedOut(task, timeout);
    }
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
