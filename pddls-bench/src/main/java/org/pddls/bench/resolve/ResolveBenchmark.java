package org.pddls.bench.resolve;

import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.pddls.bench.Harness;

/**
 * Resolve benchmark: the scaled pegs and holes for each N and the paper's examples,
 * each resolved
 * <ul>
 *   <li>cold: {@code java -jar pddls-cli.jar resolve ... --out DIR} in a fresh JVM per run (and through the
 *       {@code pddls} launcher with its AppCDS archive when given), wall time and peak RSS;
 *   <li>warm: the library, a {@code Resolver} built once, {@code resolve()} sampled after a warm-up (p50/p95);
 * </ul>
 * and the added facts of every run checked against facts computed without the resolver (plain Java over the
 * generated knowledge file for the scaled problems; the paper's facts for the examples). Any mismatch or
 * failed run makes the benchmark exit 1 after printing the table. See pddls-bench/README.md.
 */
public final class ResolveBenchmark {

  private static final PrintStream OUT = System.out;

  private ResolveBenchmark() {}

  public static void main(String[] args) throws Exception {
    ResolveOptions options;
    try {
      options = ResolveOptions.parse(args);
    } catch (IllegalArgumentException e) {
      System.err.println("error: " + e.getMessage());
      System.exit(2);
      return;
    }
    boolean temporary = options.work() == null;
    Path work = temporary ? Files.createTempDirectory("pddls-rbench-") : options.work();
    List<ResolveRow> rows;
    try {
      rows = run(options, work);
    } finally {
      if (temporary) {
        ColdRun.deleteTree(work);
      }
    }
    OUT.println();
    ResolveTable.print(rows, OUT);
    System.exit(rows.stream().allMatch(ResolveRow::ok) ? 0 : 1);
  }

  private static List<ResolveRow> run(ResolveOptions o, Path work) throws Exception {
    List<ColdRun> cold = coldCommands(o);
    printEnvironment(o, cold);
    List<ResolveCase> scenarios = o.scenarios() ? ScenarioCases.all(o.root()) : List.of();
    Path domain = o.root().resolve("src/test/resources/scenarios/pegs-and-holes/domain.pddls");
    WarmResolve warm = new WarmResolve(new Harness(o.harness()), o.warmBudgetMillis(), o.maxRuleResults());
    List<ResolveRow> rows = new ArrayList<>();
    // Case by case (inputs written just before their runs): the expected facts of N=3000 alone are 1.7 M.
    for (int i = 0; i < scenarios.size() + o.sizes().size(); i++) {
      ResolveCase c = i < scenarios.size() ? scenarios.get(i)
          : ScaledPegsAndHoles.write(o.sizes().get(i - scenarios.size()), o.seed(), domain, work.resolve("inputs"));
      try {
        List<List<ColdRun.Result>> coldResults = new ArrayList<>();
        for (ColdRun command : cold) {
          coldResults.add(coldRuns(command, c, o, work.resolve("cold")));
        }
        WarmResolve.Result w = null;
        String warmFailure = null;
        if (o.warm()) {
          OUT.printf(Locale.ROOT, "%s: warm library ...%n", c.name());
          try {
            w = warm.run(c);
          } catch (Exception | OutOfMemoryError e) {
            warmFailure = "warm: " + e;
          }
        }
        ResolveRow row = ResolveRow.of(c, coldResults.isEmpty() ? List.of() : coldResults.get(0),
            coldResults.size() < 2 ? List.of() : coldResults.get(1), w);
        row = warmFailure == null ? row : row.failedWith(warmFailure);
        OUT.printf(Locale.ROOT, "%s: %s%n", c.name(), row.ok() ? "facts OK" : row.failure());
        rows.add(row.withoutFacts());
      } catch (Exception | OutOfMemoryError e) {
        rows.add(ResolveRow.failed(c, e.toString()));
      }
    }
    return rows;
  }

  /** The runs of one cold command on one case: repeated unless one run exceeds the cold limit. */
  private static List<ColdRun.Result> coldRuns(ColdRun command, ResolveCase c, ResolveOptions o, Path work)
      throws Exception {
    Files.createDirectories(work);
    List<ColdRun.Result> results = new ArrayList<>();
    for (int i = 0; i < o.coldRuns(); i++) {
      OUT.printf(Locale.ROOT, "%s: cold %s run %d ...%n", c.name(), command.command().get(0), i + 1);
      ColdRun.Result r = command.run(c, work);
      results.add(r);
      if (r.exitCode() != 0 || r.wallNanos() > o.coldMaxMillis() * 1e6) {
        break;
      }
    }
    return results;
  }

  private static List<ColdRun> coldCommands(ResolveOptions o) {
    List<ColdRun> out = new ArrayList<>();
    if (o.cliJar() == null || !Files.isRegularFile(o.cliJar())) {
      OUT.println("no CLI jar (" + o.cliJar() + "): cold runs skipped; build it with"
          + " mvn -B -q -pl pddls-cli -am -DskipTests package");
      return out;
    }
    out.add(new ColdRun(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-jar",
        o.cliJar().toString()), o.maxRuleResults()));
    if (o.launcher() != null) {
      if (Files.isRegularFile(o.launcher())) {
        out.add(new ColdRun(List.of("sh", o.launcher().toString()), o.maxRuleResults()));
        primeLauncher(o.launcher());
      } else {
        OUT.println("no launcher " + o.launcher() + ": launcher runs skipped");
      }
    }
    return out;
  }

  /** Makes the launcher create its class-data archive now (untimed), as any first use would. */
  private static void primeLauncher(Path launcher) {
    try {
      OUT.println("launcher: first run (creates its AppCDS archive if missing or stale) ...");
      new ProcessBuilder("sh", launcher.toString(), "--version").redirectErrorStream(true)
          .redirectOutput(ProcessBuilder.Redirect.DISCARD).start().waitFor();
    } catch (java.io.IOException e) {
      OUT.println("launcher: " + e.getMessage());
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
    }
  }

  private static void printEnvironment(ResolveOptions o, List<ColdRun> cold) {
    Runtime rt = Runtime.getRuntime();
    OUT.printf(Locale.ROOT, "java %s (%s), %d cpus, bench max heap %d MB, load average %.2f%n",
        System.getProperty("java.version"), System.getProperty("java.vm.name"), rt.availableProcessors(),
        rt.maxMemory() >> 20, java.lang.management.ManagementFactory.getOperatingSystemMXBean()
            .getSystemLoadAverage());
    OUT.printf(Locale.ROOT, "cold: %s, %d runs (one if a run exceeds %d ms); warm: >= %d warm-up runs and >= %d"
            + " ms, then up to %d samples within %d ms (at least 3)%n",
        cold.isEmpty() ? "skipped" : cold.stream().map(c -> String.join(" ", c.command())).toList(),
        o.coldRuns(), o.coldMaxMillis(), o.harness().warmupIterations(), o.harness().warmupMillis(),
        o.harness().iterations(), o.warmBudgetMillis());
  }
}
