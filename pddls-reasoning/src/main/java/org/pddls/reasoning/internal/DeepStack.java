package org.pddls.reasoning.internal;

import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.FutureTask;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.function.Supplier;
import org.pddls.core.diag.CallDeadline;
import org.pddls.core.diag.Deadline;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.SourceSpan;

/**
 * Threads with a deep stack for the work that recurses on the knowledge's nesting: the OWL API indexes and
 * HermiT normalizes a class expression by recursion, ten or more frames per level, so a thousand nested
 * intersections overflow a default thread stack, whatever syntax wrote them (RDF writes nesting flat, as
 * blank nodes). The stack is reserved, not committed: only what the recursion uses costs memory. Deeper than
 * even this stack allows is bad input ({@code kb-too-deep}), never a {@link StackOverflowError}.
 */
public final class DeepStack {

  /** 512 MB: some hundred thousand levels. */
  public static final long STACK_BYTES = 512L << 20;

  private DeepStack() {}

  /** A thread running {@code work} on a deep stack (not started). */
  public static Thread thread(Runnable work, String name) {
    Thread t = new Thread(null, work, name, STACK_BYTES);
    t.setDaemon(true);
    return t;
  }

  /** Runs {@code work} on a deep-stack thread and waits for it; what it throws is rethrown. */
  public static <T> T call(String what, String where, Callable<T> work) {
    return call(what, where, Deadline.NONE, null, work);
  }

  /**
   * Like {@link #call(String, String, Callable)}, waiting no longer than {@code deadline}: then the thread is
   * interrupted and left to end on its own, and {@code expired} is thrown. Only for work whose objects no one
   * else uses (a parser's own OWL API manager): the abandoned thread may still run on for a while.
   */
  public static <T> T call(String what, String where, Deadline deadline, Supplier<? extends RuntimeException> expired,
      Callable<T> work) {
    // The deadline of the call running here is the thread's own (CallDeadline): the work keeps it.
    Deadline call = CallDeadline.current();
    FutureTask<T> future = new FutureTask<>(() -> CallDeadline.within(call, () -> {
      try {
        return work.call();
      } catch (RuntimeException | Error e) {
        throw e;
      } catch (Exception e) {
        throw new IllegalStateException(e);
      }
    }));
    Thread t = thread(future, "pddls-deep-" + what.replace(' ', '-'));
    t.start();
    try {
      if (!deadline.isBounded()) {
        return future.get();
      }
      return future.get(Math.max(deadline.remaining().toMillis(), 1), TimeUnit.MILLISECONDS);
    } catch (TimeoutException e) {
      t.interrupt();
      throw expired.get();
    } catch (InterruptedException e) {
      t.interrupt();
      Thread.currentThread().interrupt();
      throw new IllegalStateException("interrupted while " + what, e);
    } catch (ExecutionException e) {
      Throwable cause = e.getCause();
      if (cause instanceof StackOverflowError) {
        throw tooDeep(what, where);
      }
      if (cause instanceof RuntimeException r) {
        throw r;
      }
      if (cause instanceof Error err) {
        throw err;
      }
      throw new IllegalStateException(cause);
    }
  }

  public static InputException tooDeep(String what, String where) {
    return new InputException(Diagnostic.error(SourceSpan.at(where == null ? "" : where, 0, 0), "kb-too-deep",
        "the knowledge nests too deeply for " + what, "flatten the nesting (name the inner class expressions)"));
  }
}
