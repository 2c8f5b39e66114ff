package org.pddls.bench.repository;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import org.apache.jena.fuseki.main.FusekiServer;
import org.apache.jena.sparql.core.DatasetGraph;
import org.apache.jena.tdb2.DatabaseMgr;
import org.apache.jena.tdb2.sys.TDBInternal;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;
import org.pddls.planner.EmbeddedPlanner;
import org.pddls.planner.PlanningResult;
import org.pddls.repository.AddResult;
import org.pddls.repository.PlanQuery;
import org.pddls.repository.PlanQueryResult;
import org.pddls.repository.RemoteEndpoint;
import org.pddls.repository.SkillRepository;
import org.pddls.repository.SkillSelection;

/**
 * The skill repository's figures, one table: {@code repo add} throughput (embedded TDB2 and Fuseki over
 * loopback in the same run), selection warm (p50) and cold (a fresh JVM) as the repository grows, the whole
 * plan query (selection + resolve + embedded plan) warm and cold, and the size on disk.
 *
 * <pre>
 * mvn -B -q -Dpddls.target=target-rbench -pl pddls-cli,pddls-bench -am -Pbench-repository -DskipTests package
 * </pre>
 *
 * Options: {@code --domains N} (1000), {@code --skills N} per domain (10), {@code --growth 10,100,1000}
 * (domain counts of the growth rows), {@code --warm N} (20 runs), {@code --cold N} (3 processes).
 * {@code --launcher SCRIPT} (the {@code pddls} launcher: cold plan queries as a user runs them).
 * {@code --add-only} runs the two add rows alone (quick iterations on the write path).
 * {@code --cold-select DIR PROBLEM} and {@code --cold-plan DIR PROBLEM} are the fresh processes it starts.
 */
public final class RepositoryBenchmark {

  private RepositoryBenchmark() {}

  public static void main(String[] args) throws Exception {
    if (args.length > 0 && args[0].startsWith("--cold-")) {
      coldChild(args);
      return;
    }
    int domains = intOption(args, "--domains", 1000);
    int skills = intOption(args, "--skills", 10);
    int warm = intOption(args, "--warm", 20);
    int cold = intOption(args, "--cold", 3);
    boolean addOnly = Arrays.asList(args).contains("--add-only");
    List<Integer> growth = new ArrayList<>();
    for (String g : option(args, "--growth", "10,100," + domains).split(",")) {
      growth.add(Integer.parseInt(g.trim()));
    }
    Path launcher = launcher(args);
    Path work = Files.createTempDirectory("pddls-repo-bench-");
    System.out.printf(Locale.ROOT, "repository benchmark: %d domains x %d skills, warm %d runs, cold %d processes, in %s%n",
        domains, skills, warm, cold, work);
    List<String[]> rows = new ArrayList<>();

    // 1. add throughput: embedded and Fuseki, the same files.
    Path files = work.resolve("domains-" + domains);
    List<Path> domainFiles = RepositoryWorkload.writeDomains(files, domains, skills);
    Path problemFile = RepositoryWorkload.writeProblem(work);
    Path embedded = work.resolve("embedded-" + domains);
    long t0 = System.nanoTime();
    double cpu0 = processCpuSeconds();
    AddResult added;
    try (SkillRepository repo = SkillRepository.open(embedded)) {
      added = repo.add(domainFiles, null, ErrorHandler.silent());
    }
    double s = seconds(t0);
    double cpu = processCpuSeconds() - cpu0;
    rows.add(row("repo add, embedded TDB2 (" + domains * skills + " skills, one transaction)",
        fmt("%.1f s", s), fmt("%,.0f triples/s (%,d triples); %.1f s CPU of the process, %,.0f triples per CPU second",
            added.triples() / s, added.triples(), cpu, added.triples() / cpu)));
    Path fusekiData = work.resolve("fuseki-" + domains);
    DatasetGraph dsg = DatabaseMgr.connectDatasetGraph(fusekiData.toString());
    FusekiServer server = FusekiServer.create().loopback(true).port(0).add("/skills", dsg).build().start();
    try {
      RemoteEndpoint endpoint = RemoteEndpoint.builder("http://127.0.0.1:" + server.getHttpPort() + "/skills")
          .readTimeout(java.time.Duration.ofMinutes(10)).build();
      t0 = System.nanoTime();
      cpu0 = processCpuSeconds();
      try (SkillRepository repo = SkillRepository.connect(endpoint)) {
        added = repo.add(domainFiles, null, ErrorHandler.silent());
      }
      s = seconds(t0);
      cpu = processCpuSeconds() - cpu0;
      rows.add(row("repo add, Fuseki over loopback (same files)", fmt("%.1f s", s),
          fmt("%,.0f triples/s; %.1f s CPU of the process (client and server), %,.0f triples per CPU second",
              added.triples() / s, cpu, added.triples() / cpu)));
      if (addOnly) {
        print(rows);
        return;
      }
      try (SkillRepository repo = SkillRepository.connect(endpoint)) {
        Problem problem = parse(problemFile);
        double[] sel = warmSelect(repo, problem, warm);
        rows.add(row("selection warm, Fuseki (" + domains * skills + " skills)", fmt("p50 %.1f ms", sel[0]),
            fmt("p95 %.1f ms; %d selected", sel[1], (long) sel[2])));
      }
    } finally {
      server.stop();
      TDBInternal.expel(dsg);
    }

    // 2. selection warm and cold as the repository grows.
    for (int g : growth) {
      Path repoDir = g == domains ? embedded : work.resolve("embedded-" + g);
      if (g != domains) {
        List<Path> some = RepositoryWorkload.writeDomains(work.resolve("domains-" + g), g, skills);
        try (SkillRepository repo = SkillRepository.open(repoDir)) {
          repo.add(some, null, ErrorHandler.silent());
        }
      }
      double[] sel;
      long size;
      try (SkillRepository repo = SkillRepository.open(repoDir)) {
        sel = warmSelect(repo, parse(problemFile), warm);
        size = repo.sizeOnDisk();
      }
      Object[] coldRuns = coldRuns("--cold-select", repoDir, problemFile, cold);
      rows.add(row("selection, " + g * skills + " skills", fmt("warm p50 %.1f ms (p95 %.1f)", sel[0], sel[1]),
          fmt("cold %.2f s process, %.0f ms in it (%s); %d selected; on disk %.1f MB (files' length), %.1f MB"
              + " allocated (du)", coldRuns[0], coldRuns[1], coldRuns[2], (long) sel[2], size / 1e6,
              allocated(repoDir) / 1e6)));
      if (launcher != null) {
        rows.add(launcherRow("resolve", g * skills, launcher, repoDir, problemFile, cold, work));
      }
    }

    // 3. the whole plan query: selection + resolve + plan.
    try (SkillRepository repo = SkillRepository.open(embedded)) {
      Problem problem = parse(problemFile);
      List<Double> times = new ArrayList<>();
      int length = -1;
      for (int i = 0; i < Math.max(3, warm / 4); i++) {
        long t = System.nanoTime();
        PlanQueryResult r = PlanQuery.builder(repo).problem(problem).build().run(ErrorHandler.silent());
        PlanningResult p = EmbeddedPlanner.create().plan(r.resolution().domain(), r.resolution().problem());
        times.add((System.nanoTime() - t) / 1e6);
        length = ((PlanningResult.Solved) p).plan().length();
      }
      Object[] coldRuns = coldRuns("--cold-plan", embedded, problemFile, cold);
      rows.add(row("plan query (select + resolve + plan), " + domains * skills + " skills",
          fmt("warm p50 %.0f ms", percentile(times, 50)),
          fmt("cold %.2f s process, %.0f ms in it (%s); plan of %d steps", coldRuns[0], coldRuns[1], coldRuns[2],
              length)));
    }
    if (launcher != null) {
      rows.add(launcherRow("plan", domains * skills, launcher, embedded, problemFile, cold, work));
    }
    print(rows);
  }

  private static double[] warmSelect(SkillRepository repo, Problem problem, int runs) {
    List<Double> times = new ArrayList<>();
    int selected = 0;
    for (int i = 0; i < runs + 3; i++) {
      long t = System.nanoTime();
      SkillSelection sel = PlanQuery.builder(repo).problem(problem).build().select(ErrorHandler.silent());
      double ms = (System.nanoTime() - t) / 1e6;
      if (i >= 3) {
        times.add(ms);
      }
      selected = sel.selected().size();
    }
    return new double[] {percentile(times, 50), percentile(times, 95), selected};
  }

  /** Median wall time of fresh processes, the median time the work took inside them (ms), and their stages. */
  private static Object[] coldRuns(String mode, Path original, Path problem, int runs) throws Exception {
    // A copy, so that no lock or cache of this JVM touches the fresh processes' folder.
    Path repo = original.resolveSibling(original.getFileName() + "-cold" + mode);
    copyTree(original, repo);
    List<Double> wall = new ArrayList<>();
    List<Double> inside = new ArrayList<>();
    String stages = "";
    String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
    for (int i = 0; i < runs; i++) {
      long t = System.nanoTime();
      Process p = new ProcessBuilder(java, "-Dorg.slf4j.simpleLogger.defaultLogLevel=warn", "-cp",
          System.getProperty("java.class.path"), RepositoryBenchmark.class.getName(), mode, repo.toString(),
          problem.toString()).redirectErrorStream(true).start();
      String out = new String(p.getInputStream().readAllBytes());
      p.waitFor(10, TimeUnit.MINUTES);
      wall.add(seconds(t));
      List<String> lines = out.strip().lines().toList();
      try {
        inside.add(Double.parseDouble(lines.get(lines.size() - 1)));
        stages = lines.stream().filter(l -> l.startsWith("stages:")).findFirst().orElse("");
      } catch (RuntimeException e) {
        throw new IllegalStateException("the cold run failed:\n" + out);
      }
    }
    return new Object[] {percentile(wall, 50), percentile(inside, 50), stages};
  }

  /**
   * The launcher given by {@code --launcher SCRIPT}, else {@code pddls-cli/TARGET/pddls} under {@code
   * -Dpddls.root} ({@code -Dpddls.target}, the build's folder: {@code target}) when the jar beside it is
   * there, else none (the launcher rows are left out).
   */
  private static Path launcher(String[] args) {
    String given = option(args, "--launcher", null);
    if (given != null) {
      return Path.of(given);
    }
    Path script = Path.of(System.getProperty("pddls.root", "."), "pddls-cli",
        System.getProperty("pddls.target", "target"), "pddls");
    return Files.isRegularFile(script.resolveSibling("pddls-cli.jar")) ? script : null;
  }

  /**
   * A plan query as a user runs it, cold: {@code pddls resolve --repo R --problem P --out DIR} (selection and
   * resolution) or {@code pddls plan --repo R --problem P} through the launcher, with the class cache it makes
   * on its first run (one untimed run first); the median wall time of the processes.
   */
  private static String[] launcherRow(String command, int skillCount, Path launcher, Path original, Path problem,
      int runs, Path work) throws Exception {
    Path repo = original.resolveSibling(original.getFileName() + "-launcher-" + command);
    copyTree(original, repo);
    List<String> argv = new ArrayList<>(List.of("sh", launcher.toString(), command, "--repo", repo.toString(),
        "--problem", problem.toString(), "--quiet"));
    if (command.equals("resolve")) {
      argv.addAll(List.of("--out", work.resolve("launcher-out").toString()));
    }
    List<Double> wall = new ArrayList<>();
    String selected = "";
    for (int i = 0; i <= runs; i++) {
      long t = System.nanoTime();
      Process p = new ProcessBuilder(argv).redirectErrorStream(true).start();
      String out = new String(p.getInputStream().readAllBytes());
      p.waitFor(10, TimeUnit.MINUTES);
      if (p.exitValue() != 0) {
        throw new IllegalStateException("pddls " + command + " --repo failed (exit " + p.exitValue() + "):\n" + out);
      }
      if (i > 0) {
        wall.add(seconds(t));
      }
    }
    if (command.equals("resolve")) {
      String json = Files.readString(work.resolve("launcher-out").resolve("resolution.jsonld"));
      selected = "; " + (json.split("\"pddls:SelectedSkill\"", -1).length - 1) + " skills selected";
    }
    return row("`pddls " + command + " --repo`, cold through the launcher, " + skillCount + " skills",
        fmt("%.2f s", percentile(wall, 50)),
        fmt("median of %d fresh processes (%s), what a user runs%s", runs, System.getenv().getOrDefault(
            "PDDLS_JAVA", "the launcher's Java"), selected));
  }

  /** The bytes the folder's files occupy on disk ({@code du -sk}): TDB2's files are sparse. */
  private static double allocated(Path folder) throws Exception {
    Process p = new ProcessBuilder("du", "-sk", folder.toString()).redirectErrorStream(true).start();
    String out = new String(p.getInputStream().readAllBytes()).strip();
    p.waitFor(1, TimeUnit.MINUTES);
    try {
      return Double.parseDouble(out.split("\\s+")[0]) * 1024;
    } catch (RuntimeException e) {
      return -1;
    }
  }

  private static void copyTree(Path from, Path to) throws java.io.IOException {
    try (var files = Files.walk(from)) {
      for (Path f : files.toList()) {
        Path target = to.resolve(from.relativize(f).toString());
        if (Files.isDirectory(f)) {
          Files.createDirectories(target);
        } else if (!f.getFileName().toString().equals("tdb.lock")) {
          Files.copy(f, target, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        }
      }
    }
  }

  /**
   * One fresh process's plan query. Prints where the time went ({@code stages: ...}: opening the repository,
   * parsing the problem, the first selection or plan query, a second one in the same process), then the
   * total in ms on the last line.
   */
  private static void coldChild(String[] args) {
    long t = System.nanoTime();
    StringBuilder stages = new StringBuilder("stages:");
    try (SkillRepository repo = SkillRepository.open(Path.of(args[1]))) {
      stages.append(fmt(" open %.0f ms,", (System.nanoTime() - t) / 1e6));
      long s = System.nanoTime();
      Problem problem = parse(Path.of(args[2]));
      stages.append(fmt(" parse problem %.0f ms,", (System.nanoTime() - s) / 1e6));
      s = System.nanoTime();
      runOnce(args[0], repo, problem);
      stages.append(fmt(" %s %.0f ms", args[0].substring(7), (System.nanoTime() - s) / 1e6));
      double total = (System.nanoTime() - t) / 1e6;
      s = System.nanoTime();
      runOnce(args[0], repo, problem);
      stages.append(fmt("; a second one in the process %.0f ms", (System.nanoTime() - s) / 1e6));
      System.out.println(stages);
      System.out.println(total);
    }
  }

  private static void runOnce(String mode, SkillRepository repo, Problem problem) {
    if (mode.equals("--cold-select")) {
      PlanQuery.builder(repo).problem(problem).build().select(ErrorHandler.silent());
    } else {
      PlanQueryResult r = PlanQuery.builder(repo).problem(problem).build().run(ErrorHandler.silent());
      EmbeddedPlanner.create().plan(r.resolution().domain(), r.resolution().problem());
    }
  }

  private static Problem parse(Path file) {
    return PddlParser.create().parseProblem(file, new DiagnosticCollector(ErrorHandler.silent()));
  }

  private static double percentile(List<Double> values, int p) {
    List<Double> sorted = values.stream().sorted().toList();
    int i = (int) Math.ceil(p / 100.0 * sorted.size()) - 1;
    return sorted.get(Math.max(0, Math.min(sorted.size() - 1, i)));
  }

  /** CPU time of this whole process: on a shared machine, wall time also counts the other processes' turns. */
  private static double processCpuSeconds() {
    return ((com.sun.management.OperatingSystemMXBean) java.lang.management.ManagementFactory
        .getOperatingSystemMXBean()).getProcessCpuTime() / 1e9;
  }

  private static double seconds(long start) {
    return (System.nanoTime() - start) / 1e9;
  }

  private static String fmt(String f, Object... args) {
    return String.format(Locale.ROOT, f, args);
  }

  private static String[] row(String... cells) {
    return cells;
  }

  private static void print(List<String[]> rows) {
    System.out.println();
    System.out.println("| measurement | time | detail |");
    System.out.println("|---|---|---|");
    rows.forEach(r -> System.out.println("| " + String.join(" | ", r) + " |"));
  }

  private static String option(String[] args, String name, String fallback) {
    int i = Arrays.asList(args).indexOf(name);
    return i >= 0 && i + 1 < args.length ? args[i + 1] : fallback;
  }

  private static int intOption(String[] args, String name, int fallback) {
    return Integer.parseInt(option(args, name, Integer.toString(fallback)));
  }
}
