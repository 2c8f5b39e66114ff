package org.pddls.bench.cold;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.pddls.bench.OptionValues;
import org.pddls.bench.Samples;

/**
 * Cold {@code pddls resolve} against IBM's {@code pddlsc} in the same run: IBM's demo2, the paper's two
 * examples and demo2 scaled to N pillars and holes, each through the launcher on JDK 25 (AOT cache), the
 * launcher on JDK 17 (class-data archive), {@code java -jar} on JDK 17 (which uses the launcher's cache, made by
 * the launcher's first run), the same with {@code PDDLS_CDS=0} (no cache) and IBM's tool. Per case and contender:
 * one untimed run first (it makes the launcher's cache), then {@code --runs} rounds, each running every
 * contender once (so load changes hit all alike); the table gives the median wall time, the range, and the
 * facts each tool added (the same work: both add the rule's facts). Prints the table and the targets.
 *
 * <p>{@code ColdStartBenchmark --ibm PDDLSC [--runs 5] [--sizes 300,1000] [--seed 42] [--ibm-max-s 30]
 * [--root DIR] [--cli-jar JAR] [--launcher SCRIPT] [--java17 JAVA] [--java25 JAVA] [--work DIR]}. When IBM's
 * untimed run takes longer than {@code --ibm-max-s} (at N = 1000, about a minute), that run is its only one.
 */
public final class ColdStartBenchmark {

  private static final Pattern OUR_FACTS = Pattern.compile("pddls resolve: (\\d+) facts? added");

  private ColdStartBenchmark() {}

  public static void main(String[] args) throws Exception {
    Path root = Path.of(System.getProperty("pddls.root", "."));
    Path ibm = null;
    int runs = 5;
    List<Integer> sizes = List.of(300, 1000);
    long seed = 42;
    double ibmMaxS = 30;
    Path jar = null;
    Path launcher = null;
    Optional<Path> java17 = Jdks.java(17, 24);
    Optional<Path> java25 = Jdks.java(25, 1000);
    Path work = null;
    for (int i = 0; i < args.length; i++) {
      String o = args[i];
      String v = OptionValues.value(args, ++i, o);
      switch (o) {
        case "--ibm" -> ibm = Path.of(v);
        case "--runs" -> runs = Integer.parseInt(v);
        case "--sizes" -> sizes = v.isBlank() ? List.of()
            : java.util.Arrays.stream(v.split(",")).map(String::trim).map(Integer::valueOf).toList();
        case "--seed" -> seed = Long.parseLong(v);
        case "--ibm-max-s" -> ibmMaxS = Double.parseDouble(v);
        case "--root" -> root = Path.of(v);
        case "--cli-jar" -> jar = Path.of(v);
        case "--launcher" -> launcher = Path.of(v);
        case "--java17" -> java17 = Optional.of(Path.of(v));
        case "--java25" -> java25 = Optional.of(Path.of(v));
        case "--work" -> work = Path.of(v);
        default -> throw new IllegalArgumentException("unknown option " + o);
      }
    }
    jar = jar != null ? jar : root.resolve("pddls-cli/target/pddls-cli.jar");
    launcher = launcher != null ? launcher : jar.resolveSibling("pddls");
    work = work != null ? Files.createDirectories(work) : Files.createTempDirectory("pddls-cold-");

    List<Contender> contenders = new ArrayList<>();
    List<String> viaLauncher = List.of("sh", launcher.toString());
    java25.ifPresent(j -> contenders.add(new Contender("launcher, JDK 25", viaLauncher,
        Map.of("PDDLS_JAVA", j.toString()), false)));
    if (java17.isPresent()) {
      Path j = java17.get();
      contenders.add(new Contender("launcher, JDK 17", viaLauncher, Map.of("PDDLS_JAVA", j.toString()), false));
      contenders.add(new Contender("java -jar, JDK 17", List.of(j.toString(), "-jar", jar.toString()), Map.of(), false));
      // The same without the launcher's cache, which java -jar otherwise uses (the launcher ran first).
      contenders.add(new Contender("java -jar, no cache", List.of(j.toString(), "-jar", jar.toString()),
          Map.of("PDDLS_CDS", "0"), false));
    }
    if (ibm != null) {
      contenders.add(new Contender("IBM pddlsc", List.of(ibm.toString()), Map.of(), true));
    }

    Path demo = root.resolve(System.getProperty("pddls.peer", "../shared/peer/ibm-pddls-demo2")).normalize();
    Path scenarios = root.resolve("src/test/resources/scenarios");
    Path ontologies = root.resolve("ontologies/examples");
    List<ColdCase> cases = new ArrayList<>();
    cases.add(new ColdCase("IBM demo2", demo.resolve("demo2_domain.pddls"), demo.resolve("demo2_problem.pddls"),
        List.of(demo.resolve("hole_onto.ttl"), demo.resolve("objects.ttl")), true));
    cases.add(new ColdCase("paper pegs-and-holes", scenarios.resolve("pegs-and-holes/domain.pddls"),
        scenarios.resolve("pegs-and-holes/problem.pddls"),
        List.of(ontologies.resolve("pegs-and-holes.ttl"), ontologies.resolve("pegs-and-holes-objects.ttl")), false));
    cases.add(new ColdCase("paper stacking", scenarios.resolve("stacking/domain.pddls"),
        scenarios.resolve("stacking/problem.pddls"), List.of(ontologies.resolve("stacking.ttl")), false));
    for (int n : sizes) {
      cases.add(DemoScaledInputs.write(n, seed, demo.resolve("demo2_domain.pddls"), work.resolve("inputs")));
    }

    System.out.printf(Locale.ROOT, "%-22s %-20s %9s %17s %8s %8s%n", "case", "contender", "median s", "(min-max, runs)",
        "CPU s", "facts");
    Map<String, Map<String, ColdOutcome>> table = new LinkedHashMap<>();
    for (ColdCase c : cases) {
      Map<String, ColdOutcome> row = measure(c, contenders, runs, ibmMaxS, work);
      table.put(c.name(), row);
      for (Contender k : contenders) {
        ColdOutcome o = row.get(k.name());
        if (o.failure() != null) {
          System.out.printf(Locale.ROOT, "%-22s %-20s %s%n", c.name(), k.name(), o.failure());
        } else {
          Samples s = o.wall();
          System.out.printf(Locale.ROOT, "%-22s %-20s %9.2f %17s %8.2f %8d%n", c.name(), k.name(), s.median() / 1e9,
              String.format(Locale.ROOT, "(%.2f-%.2f, %d)", s.min() / 1e9, s.max() / 1e9, s.count()),
              o.cpu().median() / 1e9, o.facts());
        }
      }
    }
    System.out.println();
    Targets.print(table, sizes);
  }

  private static Map<String, ColdOutcome> measure(ColdCase c, List<Contender> contenders, int runs, double maxS,
      Path work) throws IOException, InterruptedException {
    Map<String, List<Run>> timed = new LinkedHashMap<>();
    Map<String, ColdOutcome> result = new LinkedHashMap<>();
    Map<String, Long> facts = new LinkedHashMap<>();
    for (Contender k : contenders) {
      if (k.ibm() && !c.ibmReads()) {
        result.put(k.name(), new ColdOutcome(null, null, 0, "n/a: pddlsc does not read this input"));
        continue;
      }
      Run first = run(k, c, work);
      if (first.exitCode() != 0) {
        result.put(k.name(), new ColdOutcome(null, null, 0, "failed, exit " + first.exitCode() + ": " + first.lastLine()));
        continue;
      }
      facts.put(k.name(), first.facts());
      timed.put(k.name(), new ArrayList<>());
      if (k.ibm() && first.nanos() / 1e9 > maxS) {
        timed.get(k.name()).add(first);
      }
    }
    for (int r = 0; r < runs; r++) {
      for (Contender k : contenders) {
        List<Run> t = timed.get(k.name());
        if (t != null && !(k.ibm() && t.size() == 1 && t.get(0).nanos() / 1e9 > maxS)) {
          t.add(run(k, c, work));
        }
      }
    }
    for (Contender k : contenders) {
      List<Run> t = timed.get(k.name());
      if (t != null) {
        result.put(k.name(), new ColdOutcome(new Samples(t.stream().mapToDouble(Run::nanos).toArray()),
            new Samples(t.stream().mapToDouble(x -> x.cpuSeconds() * 1e9).toArray()), facts.get(k.name()), null));
      }
    }
    return result;
  }

  private record Run(double nanos, double cpuSeconds, int exitCode, long facts, String lastLine) {}

  private static final Path GNU_TIME = Path.of("/usr/bin/time");

  private static Run run(Contender k, ColdCase c, Path work) throws IOException, InterruptedException {
    Path out = work.resolve(k.ibm() ? "ibm-problem.pddl" : "out");
    deleteTree(out);
    Path stdout = work.resolve("stdout.txt");
    Path stderr = work.resolve("stderr.txt");
    Path cpu = work.resolve("cpu.txt");
    Files.deleteIfExists(cpu);
    List<String> cmd = new ArrayList<>();
    if (Files.isExecutable(GNU_TIME)) {
      cmd.addAll(List.of(GNU_TIME.toString(), "-f", "%U %S", "-o", cpu.toString()));
    }
    cmd.addAll(k.command(c, out));
    ProcessBuilder pb = new ProcessBuilder(cmd).redirectOutput(stdout.toFile())
        .redirectError(stderr.toFile());
    pb.environment().putAll(k.environment());
    long start = System.nanoTime();
    Process p = pb.start();
    p.waitFor(30, TimeUnit.MINUTES);
    double nanos = System.nanoTime() - start;
    String err = Files.readString(stderr);
    long facts = -1;
    if (p.exitValue() == 0) {
      if (k.ibm()) {
        facts = Files.readAllLines(out).stream().filter(l -> l.startsWith("(insertable ")).count();
      } else {
        Matcher m = OUR_FACTS.matcher(err);
        facts = m.find() ? Long.parseLong(m.group(1)) : -1;
      }
    }
    String lastLine = err.lines().filter(l -> !l.isBlank()).reduce((a, b) -> b).orElse("");
    double cpuSeconds = Double.NaN;
    if (Files.exists(cpu)) {
      List<String> lines = Files.readAllLines(cpu);
      String[] us = lines.get(lines.size() - 1).trim().split(" ");
      cpuSeconds = Double.parseDouble(us[0]) + Double.parseDouble(us[1]);
    }
    return new Run(nanos, cpuSeconds, p.exitValue(), facts, lastLine);
  }

  private static void deleteTree(Path root) throws IOException {
    if (!Files.exists(root)) {
      return;
    }
    try (var files = Files.walk(root)) {
      for (Path f : files.sorted(java.util.Comparator.reverseOrder()).toList()) {
        Files.deleteIfExists(f);
      }
    }
  }
}
