package org.pddls.bench.cold;

import java.util.List;
import java.util.Locale;
import java.util.Map;

/** The cold-start targets, each met or missed by how much, from the benchmark's medians. */
final class Targets {

  private Targets() {}

  static void print(Map<String, Map<String, ColdOutcome>> table, List<Integer> sizes) {
    for (String c : List.of("IBM demo2", "paper pegs-and-holes", "paper stacking")) {
      atMost(table, c, "launcher, JDK 25", 0.35);
      atMost(table, c, "launcher, JDK 17", 0.5);
      atMost(table, c, "java -jar, JDK 17", 1.0);
      atMost(table, c, "java -jar, no cache", 1.0);
    }
    Double ibmDemo = median(table, "IBM demo2", "IBM pddlsc");
    Double ours = median(table, "IBM demo2", "launcher, JDK 25");
    if (ibmDemo != null && ours != null) {
      line("IBM demo2: launcher, JDK 25 faster than IBM pddlsc", ours < ibmDemo,
          String.format(Locale.ROOT, "wall %.2f s vs %.2f s; CPU %.2f s vs %.2f s", ours, ibmDemo,
              cpu(table, "IBM demo2", "launcher, JDK 25"), cpu(table, "IBM demo2", "IBM pddlsc")));
    }
    for (int n : sizes) {
      String c = "demo2 scaled N=" + n;
      Double ibm = median(table, c, "IBM pddlsc");
      for (String k : List.of("launcher, JDK 25", "launcher, JDK 17")) {
        Double t = median(table, c, k);
        if (n == 300 && ibm != null && t != null) {
          double ourCpu = cpu(table, c, k);
          double ibmCpu = cpu(table, c, "IBM pddlsc");
          line(c + ": " + k + " >= 3x faster than IBM", ibm / t >= 3,
              String.format(Locale.ROOT, "wall %.1fx (%.2f s vs %.2f s); CPU %.1fx (%.2f s vs %.2f s)", ibm / t, t,
                  ibm, ibmCpu / ourCpu, ourCpu, ibmCpu));
        }
        if (n == 1000) {
          atMost(table, c, k, 3.0);
        }
      }
    }
  }

  /** Met or missed by the wall-time median; the CPU-time median (user + system) beside it, judged alike. */
  private static void atMost(Map<String, Map<String, ColdOutcome>> table, String c, String k, double limit) {
    Double t = median(table, c, k);
    if (t != null) {
      ColdOutcome o = table.get(c).get(k);
      double cpu = o.cpu().median() / 1e9;
      line(String.format(Locale.ROOT, "%s: %s <= %.2f s", c, k, limit), t <= limit,
          String.format(Locale.ROOT, "wall %.2f s (%+.2f s); CPU %.2f s (%+.2f s, %s)", t, t - limit, cpu,
              cpu - limit, cpu <= limit ? "met" : "missed"));
    }
  }

  private static double cpu(Map<String, Map<String, ColdOutcome>> table, String c, String k) {
    return table.get(c).get(k).cpu().median() / 1e9;
  }

  private static void line(String target, boolean met, String figures) {
    System.out.printf(Locale.ROOT, "%-62s %-6s %s%n", target, met ? "met" : "MISSED", figures);
  }

  private static Double median(Map<String, Map<String, ColdOutcome>> table, String c, String k) {
    Map<String, ColdOutcome> row = table.get(c);
    ColdOutcome o = row == null ? null : row.get(k);
    return o == null ? null : o.medianSeconds();
  }
}
