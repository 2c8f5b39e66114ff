package org.pddls.bench;

import java.io.PrintStream;
import java.util.List;
import java.util.Locale;
import java.util.Optional;

/**
 * Prints the outcomes as plain text: one row per case and contender, the speed-up against the reference
 * (PDDL4J) on the same case, and the linearity check on the generated problems (time per MB of the largest
 * against the smallest; linear parsing keeps the ratio near 1, a ratio up to 2 is the bound we hold it to).
 */
public final class ResultTable {

  private static final String ROW = "%-34s %-13s %8s %9s %10s %10s %10s %6s %8s %11s %9s %7s%n";
  private static final double LINEARITY_LIMIT = 2.0;

  private final List<Outcome> outcomes;
  private final List<String> contenders;
  private final String reference;

  /** {@code contenders}: names in the order of the rows; {@code reference}: the one speed-ups compare to. */
  public ResultTable(List<Outcome> outcomes, List<String> contenders, String reference) {
    this.outcomes = outcomes;
    this.contenders = contenders;
    this.reference = reference;
  }

  public void print(PrintStream out) {
    List<Outcome> rows = outcomes.stream()
        .sorted(java.util.Comparator.comparingInt((Outcome o) -> caseOrder(o.input()))
            .thenComparingInt(o -> contenderOrder(o.contender())))
        .toList();
    out.printf(Locale.ROOT, ROW, "case", "parser", "input MB", "atoms", "median ms", "min ms", "max ms",
        "+-%", "MB/s", "atoms/s", "alloc MB", "x ref");
    for (Outcome o : rows) {
      if (!o.ok()) {
        out.printf(Locale.ROOT, "%-34s %-13s n/a: %s%n", o.input().name(), o.contender(), o.failure());
        continue;
      }
      Measurement m = o.measurement();
      out.printf(Locale.ROOT, ROW, o.input().name(), o.contender(), mb(o.input().totalBytes()),
          Cells.count(o.input().initAtoms()), ms(m.medianNanos()), ms(m.minNanos()),
          ms(m.maxNanos()), String.format(Locale.ROOT, "%.1f", 100 * m.spread()),
          String.format(Locale.ROOT, "%.2f", m.megabytesPerSecond()),
          String.format(Locale.ROOT, "%,.0f", m.atomsPerSecond()),
          String.format(Locale.ROOT, "%.1f", m.allocatedBytesPerParse() / 1e6), speedup(o));
    }
  }

  /** Time per MB of the largest generated case over the smallest, per contender. */
  public void printLinearity(PrintStream out, List<BenchCase> generated) {
    if (generated.size() < 2) {
      return;
    }
    BenchCase small = generated.get(0);
    BenchCase large = generated.get(generated.size() - 1);
    out.printf(Locale.ROOT, "%nLinearity (ms per input MB, %s vs %s; limit %.1fx):%n", large.name(),
        small.name(), LINEARITY_LIMIT);
    contenders.forEach(c -> {
      Optional<Measurement> s = find(c, small);
      Optional<Measurement> l = find(c, large);
      if (s.isEmpty() || l.isEmpty()) {
        out.printf(Locale.ROOT, "  %-13s n/a%n", c);
        return;
      }
      double ratio = l.get().millisPerMegabyte() / s.get().millisPerMegabyte();
      out.printf(Locale.ROOT, "  %-13s %8.2f ms/MB -> %8.2f ms/MB   ratio %.2f  %s%n", c,
          s.get().millisPerMegabyte(), l.get().millisPerMegabyte(), ratio,
          ratio <= LINEARITY_LIMIT ? "linear" : "NOT LINEAR");
    });
  }

  private int caseOrder(BenchCase c) {
    return outcomes.stream().map(o -> o.input().name()).distinct().toList().indexOf(c.name());
  }

  private int contenderOrder(String contender) {
    return contenders.indexOf(contender);
  }

  private String speedup(Outcome o) {
    return find(reference, o.input())
        .map(r -> String.format(Locale.ROOT, "%.2f", r.medianNanos() / o.measurement().medianNanos()))
        .orElse("-");
  }

  private Optional<Measurement> find(String contender, BenchCase input) {
    return outcomes.stream()
        .filter(o -> o.ok() && o.contender().equals(contender) && o.input().name().equals(input.name()))
        .map(Outcome::measurement)
        .findFirst();
  }

  private static String mb(long bytes) {
    return Cells.mb(bytes);
  }

  private static String ms(double nanos) {
    return Cells.ms(nanos);
  }
}
