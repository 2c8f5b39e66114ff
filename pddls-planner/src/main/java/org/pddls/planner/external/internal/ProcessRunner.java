package org.pddls.planner.external.internal;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;
import org.pddls.planner.PlanningException;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Runs one external command with a wall-clock limit. Output goes straight to files (the operating system
 * writes them, so a planner that prints megabytes can never block on a full pipe), and a run that
 * outlives its limit is killed with its whole process tree: Fast Downward's driver starts the
 * translator and the search as children, and killing only the driver would leave them running. What
 * will be read of the process's output (the files of its directory a filter names) is bounded too: past
 * the limit the process tree is killed as at the time limit and the outcome says so. Whatever the command
 * leaves running in its process group when it ends is killed too ({@link ProcessGroup}).
 */
public final class ProcessRunner {

  private static final Logger LOG = LoggerFactory.getLogger(ProcessRunner.class);
  /** How long killed processes get to disappear before the workspace is deleted under them. */
  private static final Duration REAP_WAIT = Duration.ofSeconds(5);
  private static final long POLL_MILLIS = 5;
  /** How often a running process's output is measured against its limit. */
  private static final long OUTPUT_POLL_MILLIS = 20;

  private ProcessRunner() {}

  /**
   * Runs {@code command} in {@code directory}, stdout and stderr to {@code stdout.txt} and
   * {@code stderr.txt} there.
   *
   * @param program what to call the program in the exception when it cannot be started
   * @param installHint what to do about a program that cannot be started
   */
  public static ProcessOutcome run(List<String> command, Path directory, Duration timeout, String program,
      String installHint) {
    return run(command, directory, timeout, Long.MAX_VALUE, name -> true, program, installHint);
  }

  /**
   * As {@link #run(List, Path, Duration, String, String)}, killing the process tree once the files in
   * {@code directory} whose names pass {@code counted} (what will be read afterwards) have grown by more
   * than {@code maxOutputBytes} ({@link ProcessOutcome#outputExceeded}).
   */
  public static ProcessOutcome run(List<String> command, Path directory, Duration timeout, long maxOutputBytes,
      Predicate<String> counted, String program, String installHint) {
    Path stdout = directory.resolve("stdout.txt");
    Path stderr = directory.resolve("stderr.txt");
    ProcessBuilder builder = new ProcessBuilder(ProcessGroup.ownGroup(command))
        .directory(directory.toFile())
        .redirectInput(ProcessBuilder.Redirect.from(nullDevice()))
        .redirectOutput(stdout.toFile())
        .redirectError(stderr.toFile());
    LOG.debug("running {} in {}", command, directory);
    long before = OutputSize.of(directory, counted);
    long start = System.nanoTime();
    Process process;
    try {
      process = builder.start();
    } catch (IOException e) {
      throw new PlanningException("cannot start " + program + " (" + command.get(0) + "): " + e.getMessage()
          + "; " + installHint, e);
    }
    ProcessGroup.started(process.pid());
    boolean finished = false;
    boolean exceeded = false;
    long deadline = start + timeout.toNanos();
    try {
      while (!finished && !exceeded) {
        long left = deadline - System.nanoTime();
        if (left <= 0) {
          break;
        }
        finished = process.waitFor(Math.min(left, TimeUnit.MILLISECONDS.toNanos(OUTPUT_POLL_MILLIS)),
            TimeUnit.NANOSECONDS);
        exceeded = OutputSize.of(directory, counted) - before > maxOutputBytes;
      }
    } catch (InterruptedException e) {
      killTree(process.toHandle());
      ProcessGroup.kill(process.pid());
      reap(process);
      Thread.currentThread().interrupt();
      throw new PlanningException(program + " was interrupted", e);
    }
    if (!finished || exceeded) {
      LOG.debug("{} exceeded {} or {} bytes of output; killing its process tree", program, timeout, maxOutputBytes);
      killTree(process.toHandle());
      reap(process);
    }
    // What the command left running in its group (a background child adopted by init) goes with it.
    ProcessGroup.kill(process.pid());
    Duration wall = Duration.ofNanos(System.nanoTime() - start);
    int exitCode = finished ? process.exitValue() : -1;
    // A process that finished between two measurements may still have written too much.
    exceeded = exceeded || OutputSize.of(directory, counted) - before > maxOutputBytes;
    return new ProcessOutcome(exitCode, !finished && !exceeded, exceeded, wall, stdout, stderr);
  }

  /**
   * Kills {@code root} and every process below it, then waits for them to go. Each process's children
   * are listed before it is killed, because once a parent dies its children are adopted elsewhere and no
   * longer show up as its descendants.
   */
  static void killTree(ProcessHandle root) {
    Deque<ProcessHandle> pending = new ArrayDeque<>();
    Set<Long> seen = new HashSet<>();
    List<ProcessHandle> killed = new ArrayList<>();
    pending.add(root);
    while (!pending.isEmpty()) {
      ProcessHandle handle = pending.poll();
      if (!seen.add(handle.pid())) {
        continue;
      }
      List<ProcessHandle> children = handle.descendants().toList();
      handle.destroyForcibly();
      killed.add(handle);
      pending.addAll(children);
      // A child started between the listing and the kill is caught by listing again.
      handle.descendants().forEach(pending::add);
    }
    // Polled rather than onExit(): a killed grandchild is a zombie until init reaps it, which can take
    // a second or more, and a zombie holds no files, so it counts as gone.
    long deadline = System.nanoTime() + REAP_WAIT.toNanos();
    for (ProcessHandle handle : killed) {
      while (running(handle) && System.nanoTime() < deadline) {
        try {
          Thread.sleep(POLL_MILLIS);
        } catch (InterruptedException e) {
          Thread.currentThread().interrupt();
          return;
        }
      }
      if (running(handle)) {
        LOG.warn("process {} did not exit after being killed", handle.pid());
      }
    }
  }

  /** Waits until the JDK has reaped our killed child, so that it is gone, not a zombie, when we return. */
  private static void reap(Process process) {
    try {
      process.waitFor(REAP_WAIT.toMillis(), TimeUnit.MILLISECONDS);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
    }
  }

  /** Alive and not a zombie (Linux tells zombies apart in /proc; elsewhere alive is all we know). */
  static boolean running(ProcessHandle handle) {
    if (!handle.isAlive()) {
      return false;
    }
    Path stat = Path.of("/proc", Long.toString(handle.pid()), "stat");
    try {
      String text = Files.readString(stat);
      // "pid (command) state ...": the command may contain blanks and parentheses, the state follows the last ')'.
      int close = text.lastIndexOf(')');
      char state = close >= 0 && close + 2 < text.length() ? text.charAt(close + 2) : '?';
      return state != 'Z' && state != 'X';
    } catch (IOException | RuntimeException e) {
      return handle.isAlive();
    }
  }

  private static java.io.File nullDevice() {
    return new java.io.File(System.getProperty("os.name").startsWith("Windows") ? "NUL" : "/dev/null");
  }
}
