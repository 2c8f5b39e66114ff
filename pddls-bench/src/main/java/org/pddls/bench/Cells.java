package org.pddls.bench;

import java.util.Locale;

/** How the benchmark tables write their numbers (one format for every table). */
public final class Cells {

  private Cells() {}

  /** Milliseconds: three decimals under 10 ms, one above. */
  public static String ms(double nanos) {
    return String.format(Locale.ROOT, nanos < 10e6 ? "%.3f" : "%.1f", nanos / 1e6);
  }

  public static String mb(long bytes) {
    return String.format(Locale.ROOT, "%.3f", bytes / 1e6);
  }

  public static String count(long n) {
    return String.format(Locale.ROOT, "%,d", n);
  }
}
