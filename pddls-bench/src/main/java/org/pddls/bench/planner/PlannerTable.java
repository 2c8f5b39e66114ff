package org.pddls.bench.planner;

import java.io.PrintStream;
import java.util.List;
import java.util.Locale;
import java.util.OptionalDouble;

/** Prints the rows as they come and the summary with the targets beside the figures. */
final class PlannerTable {

  private static final String ROW = "%-58s | %-11s %9s %6s %8s %-3s %-3s | %-11s %9s %6s %8s %-3s | %7s%n";

  private final PrintStream out;

  PlannerTable(PrintStream out) {
    this.out = out;
  }

  void header() {
    out.printf(Locale.ROOT, ROW, "problem", "ours", "s", "len", "cost", "VAL", "own", "FD lama-first", "s",
        "len", "cost", "VAL", "ours/FD");
  }

  void row(PlannerRow r) {
    Attempt o = r.ours();
    Attempt f = r.fd();
    out.printf(Locale.ROOT, ROW, r.name(), o.status(), seconds(o.nanos()), length(o), cost(o), o.val().cell(),
        o.own().cell(), f.status(), seconds(f.nanos()), length(f), cost(f), f.val().cell(),
        r.bothSolved() ? String.format(Locale.ROOT, "%.2f", r.timeRatio()) : "-");
    if (!o.note().isEmpty()) {
      out.println("    ours: " + shorten(o.note()));
    }
    if (!f.note().isEmpty() && f.status() != Attempt.Status.TIMEOUT) {
      out.println("    FD:   " + shorten(f.note()));
    }
    out.flush();
  }

  void summary(PlannerSummary s) {
    out.printf(Locale.ROOT, "%nSummary over %d problems (%d solved by both)%n", s.problems(), s.bothSolved());
    out.printf(Locale.ROOT, "  coverage            ours %d, FD %d, ours/FD %s   target >= %.0f %%  %s%n",
        s.oursSolved(), s.fdSolved(), percent(s.coverageRatio()), 100 * PlannerSummary.COVERAGE_TARGET,
        s.coverageMet() ? "met" : "NOT MET");
    out.printf(Locale.ROOT, "  time ours/FD        median %s, geometric mean %s   target median <= %.0fx  %s%n",
        ratio(s.medianTimeRatio()), ratio(s.geomeanTimeRatio()), PlannerSummary.TIME_RATIO_TARGET,
        s.timeMet() ? "met" : "NOT MET");
    out.printf(Locale.ROOT, "  time ours/FD        median %s over the %d where FD needed >= %.0f s%n",
        ratio(s.medianTimeRatioSlowFd()), s.slowFdSolved(), PlannerSummary.SLOW_FD_NANOS / 1e9);
    out.printf(Locale.ROOT, "  plan length ours/FD median %s, mean %s%n", ratio(s.medianLengthRatio()),
        ratio(s.meanLengthRatio()));
    out.printf(Locale.ROOT, "  invalid plans       ours %d, FD %d   target 0  %s%n", s.oursInvalid(),
        s.fdInvalid(), s.invalidPlans() == 0 ? "met" : "NOT MET");
    out.println("  only ours solved    " + names(s.onlyOurs()));
    out.println("  only FD solved      " + names(s.onlyFd()));
    out.println("  VAL gave no verdict " + names(s.unchecked()));
    out.flush();
  }

  /**
   * Our search's expansions per second of search time, per domain (the problem's folder), over every
   * attempt that reported its figures, solved or not.
   */
  void expansionRates(List<PlannerRow> rows) {
    java.util.Map<String, long[]> expanded = new java.util.TreeMap<>();
    java.util.Map<String, double[]> seconds = new java.util.TreeMap<>();
    for (PlannerRow r : rows) {
      org.pddls.planner.PlanningStatistics st = r.ours().statistics();
      if (st.expanded() < 0) {
        continue;
      }
      String domain = r.name().substring(0, Math.max(0, r.name().indexOf('/')));
      expanded.computeIfAbsent(domain, k -> new long[1])[0] += st.expanded();
      seconds.computeIfAbsent(domain, k -> new double[1])[0] += st.search().toNanos() / 1e9;
    }
    out.printf(Locale.ROOT, "%nOur expansions per second of search, per domain%n");
    out.printf(Locale.ROOT, "  %-56s %12s %9s %12s%n", "domain", "expanded", "search s", "expanded/s");
    for (var e : expanded.entrySet()) {
      double s = seconds.get(e.getKey())[0];
      out.printf(Locale.ROOT, "  %-56s %12d %9.2f %12s%n", e.getKey(), e.getValue()[0], s,
          s > 0 ? String.format(Locale.ROOT, "%.0f", e.getValue()[0] / s) : "-");
    }
    out.flush();
  }

  private static String names(List<String> names) {
    return names.isEmpty() ? "none" : names.size() + ": " + String.join(", ", names);
  }

  private static String percent(OptionalDouble v) {
    return v.isPresent() ? String.format(Locale.ROOT, "%.1f %%", 100 * v.getAsDouble()) : "n/a";
  }

  private static String ratio(OptionalDouble v) {
    return v.isPresent() ? String.format(Locale.ROOT, "%.2fx", v.getAsDouble()) : "n/a";
  }

  private static String seconds(double nanos) {
    return String.format(Locale.ROOT, "%.3f", nanos / 1e9);
  }

  private static String length(Attempt a) {
    return a.length() < 0 ? "-" : Integer.toString(a.length());
  }

  private static String cost(Attempt a) {
    if (Double.isNaN(a.cost())) {
      return "-";
    }
    return a.cost() == Math.rint(a.cost()) ? Long.toString((long) a.cost())
        : String.format(Locale.ROOT, "%.2f", a.cost());
  }

  private static String shorten(String note) {
    String line = note.replace('\n', ' ');
    return line.length() > 300 ? line.substring(0, 300) + "..." : line;
  }
}
