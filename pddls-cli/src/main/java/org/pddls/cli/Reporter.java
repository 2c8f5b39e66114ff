package org.pddls.cli;

import java.io.PrintWriter;
import java.util.HashSet;
import java.util.Set;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.diag.Severity;
import org.pddls.core.model.SourceSpan;

/**
 * Prints diagnostics gcc-style on the command's error stream as the library reports them, and counts them
 * so that a command can tell at the end whether it failed. Diagnostics already printed are remembered, so
 * that an {@link InputException} carrying them, or a later stage finding the same thing at the same place
 * (a domain's context seen again through its problem), does not print them twice.
 */
final class Reporter implements ErrorHandler {

  /** Where findings about the command line itself are reported: {@code pddls: error: ...}, as gcc does. */
  static final SourceSpan TOOL = new SourceSpan("pddls", 0, 0, 0, 0);

  private final PrintWriter err;
  private final Set<String> printed = new HashSet<>();
  private int errors;
  private int warnings;

  Reporter(PrintWriter err) {
    this.err = err;
  }

  @Override
  public void report(Diagnostic diagnostic) {
    String line = diagnostic.format();
    if (!printed.add(line)) {
      return;
    }
    if (diagnostic.severity() == Severity.WARNING) {
      warnings++;
    } else {
      errors++;
    }
    err.println(line);
    err.flush();
  }

  /** Prints whatever of the exception's diagnostics has not been printed yet. */
  void report(InputException e) {
    if (e.diagnostics().isEmpty()) {
      error(TOOL, "input", e.getMessage(), "");
      return;
    }
    e.diagnostics().forEach(this::report);
  }

  /** A finding of the command itself, about a whole file or an option rather than a position. */
  void error(String file, String code, String message, String hint) {
    error(new SourceSpan(file, 0, 0, 0, 0), code, message, hint);
  }

  void warning(String file, String code, String message, String hint) {
    report(Diagnostic.warning(new SourceSpan(file, 0, 0, 0, 0), code, message, hint));
  }

  private void error(SourceSpan span, String code, String message, String hint) {
    report(Diagnostic.error(span, code, message, hint));
  }

  int errorCount() {
    return errors;
  }

  int warningCount() {
    return warnings;
  }

  boolean hasErrors() {
    return errors > 0;
  }
}
