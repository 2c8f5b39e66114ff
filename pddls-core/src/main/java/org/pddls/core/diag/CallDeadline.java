package org.pddls.core.diag;

import java.util.function.Supplier;

/**
 * The deadline of the library call that runs on this thread, for callers that bound one call rather than a
 * whole component: a robot controller's resolution of the current scene, a service's request. Every stage
 * that cuts its own timeout to a {@link Deadline} (an OWL task, a rule) cuts it to this one too, so a call
 * ends by its deadline even inside a long task. Calls nest: an inner call's deadline never extends an outer
 * one's.
 */
public final class CallDeadline {

  private static final ThreadLocal<Deadline> CURRENT = ThreadLocal.withInitial(() -> Deadline.NONE);

  private CallDeadline() {}

  /** The deadline of the call running on this thread; {@link Deadline#NONE} outside any bounded call. */
  public static Deadline current() {
    return CURRENT.get();
  }

  /** {@code timeout} cut to what is left of the current call, as {@link Deadline#bound} cuts it. */
  public static java.time.Duration bound(java.time.Duration timeout) {
    return current().bound(timeout);
  }

  /** Runs {@code work} as a call bounded by {@code deadline} (and by the enclosing call's, if earlier). */
  public static <T> T within(Deadline deadline, Supplier<T> work) {
    Deadline outer = CURRENT.get();
    CURRENT.set(outer.earlier(deadline));
    try {
      return work.get();
    } finally {
      CURRENT.set(outer);
    }
  }
}
