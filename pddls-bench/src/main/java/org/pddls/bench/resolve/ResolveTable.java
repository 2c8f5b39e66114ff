package org.pddls.bench.resolve;

import java.io.PrintStream;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.pddls.bench.Cells;

/**
 * Prints the resolve benchmark as plain text: per case the cold wall time of {@code java -jar} (median of
 * the runs, and the range), the peak RSS (median), the cold wall time through the {@code pddls} launcher
 * (AppCDS, median), the warm library's prepare time and resolve p50/p95 (and how many samples),
 * the facts added and expected, and IBM's implementation's time for the same N where it was measured.
 */
final class ResolveTable {

  private static final String ROW = "%-16s %11s %18s %7s %12s %11s %11s %11s %4s %10s %10s %-4s %7s %7s%n";
  /** IBM's implementation on a 2-core machine (measured on IBM's tool): N -> seconds. */
  static final Map<Integer, Double> IBM_SECONDS = Map.of(10, 1.0, 100, 1.75, 300, 7.2, 1000, 67.5);

  private ResolveTable() {}

  static void print(List<ResolveRow> rows, PrintStream out) {
    out.printf(Locale.ROOT, ROW, "case", "cold wall s", "(min-max, runs)", "RSS MB", "launcher s", "prepare ms", "warm p50 ms",
        "warm p95 ms", "n", "facts", "expected", "OK", "IBM s", "x IBM");
    for (ResolveRow r : rows) {
      if (r.cold() == null && r.warm() == null) {
        out.printf(Locale.ROOT, "%-16s n/a: %s%n", r.input().name(), r.failure());
        continue;
      }
      Double seed = IBM_SECONDS.get(r.input().size());
      out.printf(Locale.ROOT, ROW, r.input().name(),
          r.cold() == null ? "-" : seconds(r.cold().median()),
          r.cold() == null ? "-" : "(" + seconds(r.cold().min()) + "-" + seconds(r.cold().max()) + ", "
              + r.cold().count() + ")",
          r.cold() == null ? "-" : Long.toString(Math.round(r.medianPeakRssKb() / 1024.0)),
          r.launcher() == null ? "-" : seconds(r.launcher().median()),
          r.warm() == null ? "-" : ms(r.warm().prepareNanos()),
          r.warm() == null ? "-" : ms(r.warm().resolve().median()),
          r.warm() == null ? "-" : ms(r.warm().resolve().percentile(95)),
          r.warm() == null ? "-" : Integer.toString(r.warm().resolve().count()),
          Cells.count(r.factsAdded()),
          Cells.count(r.factsExpected()),
          r.ok() ? "OK" : "FAIL",
          seed == null ? "-" : String.format(Locale.ROOT, "%.2f", seed),
          seed == null || r.cold() == null ? "-"
              : String.format(Locale.ROOT, "%.1f", seed / (r.cold().median() / 1e9)));
    }
    for (ResolveRow r : rows) {
      if (!r.ok()) {
        out.printf(Locale.ROOT, "FAILED %s: %s%n", r.input().name(), r.failure());
      }
    }
  }

  private static String seconds(double nanos) {
    return String.format(Locale.ROOT, "%.2f", nanos / 1e9);
  }

  private static String ms(double nanos) {
    return Cells.ms(nanos);
  }
}
