package org.pddls.core.parser.internal;

import java.util.ArrayList;
import java.util.List;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;

/**
 * Holds the diagnostics of the streaming parse until it is known to succeed: when it gives up, the classic
 * parse runs and reports everything itself, so nothing may have reached the caller's handler yet.
 */
final class DiagnosticBuffer implements ErrorHandler {

  private final List<Diagnostic> held = new ArrayList<>();

  @Override
  public void report(Diagnostic diagnostic) {
    held.add(diagnostic);
  }

  int size() {
    return held.size();
  }

  /** Moves the diagnostics from {@code from} to the end so that they come at {@code to} (before the rest). */
  void moveTail(int from, int to) {
    List<Diagnostic> tail = new ArrayList<>(held.subList(from, held.size()));
    held.subList(from, held.size()).clear();
    held.addAll(to, tail);
  }

  /** Drops the diagnostics in [from, to). */
  void drop(int from, int to) {
    held.subList(from, to).clear();
  }

  void replayTo(ErrorHandler handler) {
    for (Diagnostic d : held) {
      handler.report(d);
    }
  }
}
