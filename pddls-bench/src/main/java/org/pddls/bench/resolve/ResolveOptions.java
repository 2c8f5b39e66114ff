package org.pddls.bench.resolve;

import static org.pddls.bench.OptionValues.value;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.pddls.bench.HarnessSettings;

/**
 * Command line of {@link ResolveBenchmark}: {@code [--root DIR] [--cli-jar JAR] [--launcher SCRIPT]
 * [--sizes 10,100,300,1000,3000] [--seed 42] [--scenarios true] [--cold-runs 3] [--cold-max-ms 120000]
 * [--warm true] [--warmup-iterations 2] [--warmup-ms 2000] [--iterations 50] [--warm-budget-ms 10000]
 * [--max-rule-results 10000000] [--work DIR]}. The root (repository, for the scenarios and the paper's domain) defaults to the system
 * property {@code pddls.root}; without {@code --cli-jar}, or when the jar is missing, cold runs are skipped.
 *
 * @param launcher also time the {@code pddls} launcher (AppCDS) cold, besides {@code java -jar}
 * @param maxRuleResults the most facts one rule may give (warm: the library setting; cold: --max-rule-results)
 * @param coldMaxMillis a cold run slower than this is not repeated (one run is reported)
 */
record ResolveOptions(Path root, Path cliJar, Path launcher, List<Integer> sizes, long seed, boolean scenarios,
    int coldRuns, long coldMaxMillis, boolean warm, HarnessSettings harness, long warmBudgetMillis,
    long maxRuleResults, Path work) {

  static ResolveOptions parse(String[] args) {
    String root = System.getProperty("pddls.root");
    Path jar = null;
    Path launcher = null;
    List<Integer> sizes = List.of(10, 100, 300, 1000, 3000);
    long seed = 42;
    boolean scenarios = true;
    int coldRuns = 3;
    long coldMax = 120_000;
    boolean warm = true;
    HarnessSettings h = new HarnessSettings(2, 2_000, 50, 0);
    long budget = 10_000;
    long maxRuleResults = 10_000_000;
    Path work = null;
    for (int i = 0; i < args.length; i++) {
      String a = args[i];
      String v = value(args, ++i, a);
      switch (a) {
        case "--root" -> root = v;
        case "--cli-jar" -> jar = v.isBlank() ? null : Path.of(v);
        case "--launcher" -> launcher = v.isBlank() ? null : Path.of(v);
        case "--sizes" -> sizes = ints(v);
        case "--seed" -> seed = Long.parseLong(v);
        case "--scenarios" -> scenarios = Boolean.parseBoolean(v);
        case "--cold-runs" -> coldRuns = Integer.parseInt(v);
        case "--cold-max-ms" -> coldMax = Long.parseLong(v);
        case "--warm" -> warm = Boolean.parseBoolean(v);
        case "--warmup-iterations" -> h = new HarnessSettings(Integer.parseInt(v), h.warmupMillis(),
            h.iterations(), 0);
        case "--warmup-ms" -> h = new HarnessSettings(h.warmupIterations(), Long.parseLong(v), h.iterations(), 0);
        case "--iterations" -> h = new HarnessSettings(h.warmupIterations(), h.warmupMillis(),
            Integer.parseInt(v), 0);
        case "--warm-budget-ms" -> budget = Long.parseLong(v);
        case "--max-rule-results" -> maxRuleResults = Long.parseLong(v);
        case "--work" -> work = Path.of(v);
        default -> throw new IllegalArgumentException("unknown option " + a);
      }
    }
    if (root == null || root.isBlank()) {
      throw new IllegalArgumentException("no repository root: --root DIR or -Dpddls.root=DIR");
    }
    if (h.iterations() < 3) {
      throw new IllegalArgumentException("--iterations must be at least 3");
    }
    return new ResolveOptions(Path.of(root), jar, launcher, sizes, seed, scenarios, coldRuns, coldMax, warm, h,
        budget, maxRuleResults, work);
  }

  private static List<Integer> ints(String csv) {
    List<Integer> out = new ArrayList<>();
    for (String s : csv.split(",")) {
      if (!s.isBlank()) {
        out.add(Integer.parseInt(s.trim().replace("_", "")));
      }
    }
    return out;
  }
}
