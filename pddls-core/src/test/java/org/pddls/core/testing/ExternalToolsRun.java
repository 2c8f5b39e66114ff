package org.pddls.core.testing;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

/**
 * One finished run of an external tool. Output goes to files in the working folder, never to pipes: VAL's
 * Parser dumps its whole syntax tree (megabytes for a large problem) and a full pipe would block it.
 *
 * @param exitCode the process's exit code, or -1 when it was killed on timeout
 */
public record ExternalToolsRun(List<String> command, int exitCode, boolean timedOut, Path stdout, Path stderr,
    Duration elapsed) {

  public boolean succeeded() {
    return !timedOut && exitCode == 0;
  }

  /**
   * Runs {@code command} in {@code workDir} and waits at most {@code timeout}. On timeout the process and
   * every descendant is killed (Fast Downward's driver runs the translator as a child process, which
   * would otherwise outlive the test).
   */
  public static ExternalToolsRun run(List<String> command, Path workDir, Duration timeout) throws IOException {
    Path out = workDir.resolve("tool.stdout");
    Path err = workDir.resolve("tool.stderr");
    long start = System.nanoTime();
    Process process =
        new ProcessBuilder(command)
            .directory(workDir.toFile())
            .redirectInput(ProcessBuilder.Redirect.from(nullDevice()))
            .redirectOutput(out.toFile())
            .redirectError(err.toFile())
            .start();
    boolean finished;
    try {
      finished = process.waitFor(timeout.toMillis(), TimeUnit.MILLISECONDS);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      finished = false;
    }
    if (!finished) {
      kill(process);
    }
    Duration elapsed = Duration.ofNanos(System.nanoTime() - start);
    return new ExternalToolsRun(
        List.copyOf(command), finished ? process.exitValue() : -1, !finished, out, err, elapsed);
  }

  private static void kill(Process process) {
    // Descendants first: once the parent is gone its children are re-parented and harder to find.
    process.descendants().forEach(ProcessHandle::destroyForcibly);
    process.destroyForcibly();
    try {
      process.waitFor(10, TimeUnit.SECONDS);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
    }
  }

  private static java.io.File nullDevice() {
    return new java.io.File(System.getProperty("os.name").startsWith("Windows") ? "NUL" : "/dev/null");
  }

  /** Both output files as text, for parsing a tool's verdict (stdout first). */
  public String output() {
    try {
      return text(stdout) + "\n" + text(stderr);
    } catch (IOException e) {
      throw new UncheckedIOException("cannot read the output of " + command, e);
    }
  }

  /** The last lines of stderr, or of stdout when stderr is empty: what to show when a run failed. */
  public String tail(int maxLines) {
    try {
      List<String> lines = text(stderr).lines().toList();
      if (lines.stream().allMatch(String::isBlank)) {
        lines = text(stdout).lines().toList();
      }
      return String.join("\n", lines.subList(Math.max(0, lines.size() - maxLines), lines.size()));
    } catch (IOException e) {
      return "(output unreadable: " + e.getMessage() + ")";
    }
  }

  // Lenient decoding: tools echo names from the input, and a broken byte must not hide their verdict.
  private static String text(Path file) throws IOException {
    return new String(Files.readAllBytes(file), StandardCharsets.UTF_8);
  }

  /** Deletes a folder and everything in it; null or absent is fine. */
  public static void deleteTree(Path dir) {
    if (dir == null || !Files.exists(dir)) {
      return;
    }
    try (Stream<Path> walk = Files.walk(dir)) {
      for (Path p : walk.sorted(Comparator.reverseOrder()).toList()) {
        Files.deleteIfExists(p);
      }
    } catch (IOException e) {
      throw new UncheckedIOException("cannot delete " + dir, e);
    }
  }
}
