package org.pddls.bench.resolve;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;

/**
 * {@code pddls resolve ... --out DIR} as users run it, one fresh JVM per run: wall time from before the
 * process starts to after it ends, and peak resident memory. Peak RSS comes from GNU time ({@code
 * /usr/bin/time -f %M}, the kernel's maxrss of the child) when it is installed, else from polling the
 * child's {@code VmHWM} (a high-water mark, so a poll can only miss the last milliseconds' growth).
 *
 * @param command the command that starts the CLI, e.g. {@code [java, -jar, pddls-cli.jar]} or a launcher
 * @param maxRuleResults passed as {@code --max-rule-results}, so that N = 3000's 1.6 M facts are allowed
 */
record ColdRun(List<String> command, long maxRuleResults) {

  private static final Path GNU_TIME = Path.of("/usr/bin/time");

  /** One run's figures; {@code facts} are those added to {@code DIR/problem.pddl}. */
  record Result(double wallNanos, long peakRssKb, int exitCode, Set<List<String>> facts, String stderr) {}

  Result run(ResolveCase c, Path work) throws IOException, InterruptedException {
    Path out = work.resolve("out");
    deleteTree(out);
    Path timeFile = work.resolve("time.txt");
    Path log = work.resolve("stderr.txt");
    Files.deleteIfExists(timeFile);
    boolean gnuTime = Files.isExecutable(GNU_TIME);
    List<String> cmd = new ArrayList<>();
    if (gnuTime) {
      cmd.addAll(List.of(GNU_TIME.toString(), "-f", "%M", "-o", timeFile.toString()));
    }
    cmd.addAll(command);
    cmd.add("resolve");
    c.domains().forEach(d -> cmd.addAll(List.of("--domain", d.toString())));
    cmd.addAll(List.of("--problem", c.problem().toString()));
    c.knowledge().forEach(k -> cmd.addAll(List.of("--kb", k.toString())));
    cmd.addAll(List.of("--out", out.toString(), "--max-rule-results", Long.toString(maxRuleResults)));
    ProcessBuilder pb = new ProcessBuilder(cmd).redirectOutput(ProcessBuilder.Redirect.DISCARD)
        .redirectError(log.toFile());
    long start = System.nanoTime();
    Process p = pb.start();
    long hwm = 0;
    while (!p.waitFor(10, java.util.concurrent.TimeUnit.MILLISECONDS)) {
      if (!gnuTime) {
        hwm = Math.max(hwm, vmHwmKb(p.pid()));
      }
    }
    long wall = System.nanoTime() - start;
    if (gnuTime && Files.exists(timeFile)) {
      List<String> lines = Files.readAllLines(timeFile);
      hwm = Long.parseLong(lines.get(lines.size() - 1).trim());
    }
    String stderr = Files.readString(log);
    Set<List<String>> facts = p.exitValue() == 0
        ? AddedFacts.of(c.problem(), out.resolve("problem.pddl")) : Set.of();
    return new Result(wall, hwm, p.exitValue(), facts, stderr);
  }

  private static long vmHwmKb(long pid) {
    try {
      for (String line : Files.readAllLines(Path.of("/proc", Long.toString(pid), "status"))) {
        if (line.startsWith("VmHWM:")) {
          return Long.parseLong(line.replaceAll("\\D", ""));
        }
      }
    } catch (IOException | RuntimeException e) {
      // the process ended between two polls
    }
    return 0;
  }

  static void deleteTree(Path root) throws IOException {
    if (!Files.exists(root)) {
      return;
    }
    try (Stream<Path> files = Files.walk(root)) {
      for (Path f : files.sorted(Comparator.reverseOrder()).toList()) {
        Files.deleteIfExists(f);
      }
    }
  }
}
