package org.pddls.bench;

import java.io.PrintStream;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;

/**
 * The untimed first parse of every case by every contender, before measuring: proves the contender accepts the
 * case and reads every init element, fixes the atom count of corpus cases, and keeps the run finite. A
 * contender whose single parse exceeds the time limit is not measured on that case, nor on the larger cases
 * of the same family (generated shape), since parse time only grows with size; a parse still running at twice
 * the limit is stopped.
 */
final class Screening {

  private final Iterable<ParserContender> contenders;
  private final long limitNanos;
  private final long stackBytes;
  private final PrintStream log;
  private final Map<String, String> rejected = new HashMap<>();
  private final Map<String, String> tooSlowInFamily = new HashMap<>();

  Screening(Iterable<ParserContender> contenders, long limitMillis, long stackBytes, PrintStream log) {
    this.contenders = contenders;
    this.stackBytes = stackBytes;
    this.limitNanos = limitMillis * 1_000_000;
    this.log = log;
  }

  /**
   * Screens one case (cases of a family in ascending size) and returns it with its init atom count: the
   * generator's for generated cases; for corpus cases our parser's where it works, PDDL4J's otherwise. A
   * contender counting differently is reported, as it did not read the same problem.
   */
  BenchCase screen(BenchCase c, String family) {
    Map<String, Long> counts = new LinkedHashMap<>();
    for (ParserContender p : contenders) {
      String slow = family == null ? null : tooSlowInFamily.get(p.name() + "\u0000" + family);
      if (slow != null) {
        rejected.put(key(p, c), "skipped: over the time limit already on " + slow);
        continue;
      }
      try {
        Timed timed = parseWithinLimit(p, c);
        counts.put(p.name(), p.initAtoms(timed.result()));
        if (timed.nanos() > limitNanos) {
          tooSlow(p, c, family, String.format(Locale.ROOT, "a single (cold) parse took %.1f s, over the %.0f s "
              + "limit: not measured", timed.nanos() / 1e9, limitNanos / 1e9));
        }
      } catch (TimeLimitExceeded e) {
        tooSlow(p, c, family, String.format(Locale.ROOT, "a single (cold) parse did not end within the %.0f s "
            + "limit: stopped, not measured", limitNanos / 1e9));
      } catch (Exception | LinkageError | StackOverflowError e) {
        rejected.put(key(p, c), describe(e));
      }
    }
    long expected = c.initAtoms() >= 0 ? c.initAtoms() : counts.values().stream().findFirst().orElse(-1L);
    counts.forEach((name, n) -> {
      if (n != expected) {
        log.printf(Locale.ROOT, "note: %s counts %,d init elements in %s, expected %,d%n", name, n, c.name(),
            expected);
      }
    });
    return c.withInitAtoms(expected);
  }

  private void tooSlow(ParserContender p, BenchCase c, String family, String why) {
    rejected.put(key(p, c), why);
    if (family != null) {
      tooSlowInFamily.put(p.name() + "\u0000" + family, c.name());
    }
  }

  /**
   * Parses on a thread of its own (same stack size as the bench thread) and stops it at twice the limit: a
   * parser with super-linear checks (PDDL4J looks every init object up in a list) would otherwise hold the
   * run for many minutes on one case. {@code Thread.stop} is the only way to end a loop that does not poll
   * for interrupts; the parser and its half-built result are discarded afterwards.
   */
  @SuppressWarnings({"deprecation", "removal"})
  private Timed parseWithinLimit(ParserContender p, BenchCase c) throws Exception {
    Object[] result = new Object[1];
    Throwable[] failure = new Throwable[1];
    long[] nanos = new long[1];
    Thread t = new Thread(null, () -> {
      long start = System.nanoTime();
      try {
        result[0] = p.parse(c);
      } catch (Throwable e) {
        failure[0] = e;
      }
      nanos[0] = System.nanoTime() - start;
    }, "screen-" + p.name(), stackBytes);
    t.start();
    t.join(2 * limitNanos / 1_000_000);
    if (t.isAlive()) {
      t.stop();
      t.join();
      throw new TimeLimitExceeded();
    }
    if (failure[0] instanceof Exception e) {
      throw e;
    }
    if (failure[0] instanceof Error e) {
      throw e;
    }
    return new Timed(result[0], nanos[0]);
  }

  private record Timed(Object result, long nanos) {}

  private static final class TimeLimitExceeded extends Exception {
    private static final long serialVersionUID = 1L;

    TimeLimitExceeded() {
      super(null, null, false, false);
    }
  }

  /** Why the contender is not measured on the case, or null if it is. */
  String rejection(ParserContender p, BenchCase c) {
    return rejected.get(key(p, c));
  }

  private static String key(ParserContender p, BenchCase c) {
    return p.name() + "\u0000" + c.name();
  }

  private static String describe(Throwable e) {
    if (e instanceof UnsupportedOperationException) {
      return "not implemented yet (" + e.getMessage() + ")";
    }
    String msg = (e.getClass().getSimpleName() + ": " + e.getMessage()).replaceAll("\\s+", " ");
    return msg.length() > 110 ? msg.substring(0, 110) + "..." : msg;
  }
}
