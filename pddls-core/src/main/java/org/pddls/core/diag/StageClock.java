package org.pddls.core.diag;

import java.time.Duration;
import java.util.function.Supplier;
import org.pddls.core.model.SourceSpan;

/**
 * The steps of one stage's loop (parsing a file, checking a model, naming its symbols, a resolver's pass)
 * under a deadline, by default the call's ({@link CallDeadline}): so that a command ends soon after its
 * deadline whatever stage its time goes to, not only in the stages that bound their own work. A step is a
 * counter; the clock is read every {@value #INTERVAL} steps, which a loop over millions of items does not
 * notice. Past the deadline, {@link #tick()} throws {@link DeadlinePassedException}.
 *
 * <p>Not thread-safe: one clock per loop and thread. A worker thread, which has no call of its own, takes
 * {@link #of(String, SourceSpan, Deadline)} with the deadline of the thread that gave it the work.
 */
public final class StageClock {

  /** How many steps pass between two looks at the clock. */
  public static final int INTERVAL = 4096;

  private final Deadline deadline;
  private final int interval;
  private final Supplier<? extends RuntimeException> expired;
  private int untilClock;

  private StageClock(Deadline deadline, int interval, Supplier<? extends RuntimeException> expired) {
    if (interval < 1) {
      throw new IllegalArgumentException("interval must be positive: " + interval);
    }
    this.deadline = deadline;
    this.interval = interval;
    this.expired = expired;
    this.untilClock = interval;
  }

  /** A clock of the call running on this thread; {@code stage} names the work in the error. */
  public static StageClock of(String stage, SourceSpan where) {
    return of(stage, where, CallDeadline.current());
  }

  public static StageClock of(String stage, SourceSpan where, Deadline deadline) {
    SourceSpan at = where == null ? SourceSpan.NONE : where;
    return new StageClock(deadline, INTERVAL, () -> new DeadlinePassedException(stage, at, deadline.budget()));
  }

  /**
   * A clock that reads {@code deadline} every {@code interval} steps and, past it, throws what {@code expired}
   * gives: for a stage whose timeout has an error of its own (a reasoning task's).
   */
  public static StageClock of(Deadline deadline, int interval, Supplier<? extends RuntimeException> expired) {
    return new StageClock(deadline, interval, expired);
  }

  /** One step: past the deadline (read every {@value #INTERVAL} steps, or the clock's own interval), the stage ends. */
  public void tick() {
    if (--untilClock <= 0) {
      untilClock = interval;
      check();
    }
  }

  /** Reads the clock now: between stages, before work that does not tick. */
  public void check() {
    if (deadline.expired()) {
      throw expired.get();
    }
  }

  /** A stage that ran past the deadline: its diagnostic names the stage and the time given. */
  public static final class DeadlinePassedException extends InputException {
    private static final long serialVersionUID = 1L;

    private final String stage;
    private final Duration budget;

    DeadlinePassedException(String stage, SourceSpan where, Duration budget) {
      super(Diagnostic.error(where, "timeout",
          stage + " did not finish by the deadline" + (budget == null ? "" : " of " + seconds(budget)),
          "raise the call's deadline (CallDeadline.within) or give a smaller input"));
      this.stage = stage;
      this.budget = budget;
    }

    /** The same error at {@code where}: how far the stage got, when the stage knows it (a parser's token). */
    public DeadlinePassedException at(SourceSpan where) {
      return new DeadlinePassedException(stage, where, budget);
    }

    private static String seconds(Duration d) {
      return java.math.BigDecimal.valueOf(d.getSeconds()).add(java.math.BigDecimal.valueOf(d.getNano(), 9))
          .stripTrailingZeros().toPlainString() + " s";
    }
  }
}
