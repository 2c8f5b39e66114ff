package org.pddls.cli;

import java.io.PrintWriter;
import java.util.Locale;

/**
 * Stage lines of long work on stderr, each with the time since the command started
 * ({@code pddls resolve: [  1.2 s] classifying...}), or nothing at all: output that goes to a file or
 * a pipe stays free of them unless asked for.
 */
final class Progress {

  private final String command;
  private final PrintWriter err;
  private final boolean shown;
  private final long start = System.nanoTime();

  Progress(String command, PrintWriter err, boolean shown) {
    this.command = command;
    this.err = err;
    this.shown = shown;
  }

  void step(String what) {
    if (shown) {
      err.printf(Locale.ROOT, "%s: [%5.1f s] %s...%n", command, seconds(), what);
      err.flush();
    }
  }

  void done() {
    if (shown) {
      err.printf(Locale.ROOT, "%s: [%5.1f s] done%n", command, seconds());
    }
  }

  private double seconds() {
    return (System.nanoTime() - start) / 1e9;
  }
}
