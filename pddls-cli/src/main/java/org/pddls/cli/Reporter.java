package org.pddls.cli;

import java.io.PrintWriter;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.diag.Severity;
import org.pddls.core.model.SourceSpan;

/**
 * Prints diagnostics gcc-style on the command's error stream as the library reports them, and counts them
 * so that a command can tell at the end whether it failed. Diagnostics already printed are remembered, so
 * that an {@link InputException} carrying them, or a later stage finding the same thing at the same place
 * (a domain's context seen again through its problem), does not print them twice. At most
 * {@value #MAX_PER_FILE} diagnostics are printed per file (a garbage input can have a million); the rest are
 * counted, and {@link #finish()} says how many there were. Words longer than {@value #LONG_WORD}
 * characters (a name of megabytes) are cut to their first {@value Messages#MAX_QUOTED}. Hints that name a
 * library setting name the command-line option that sets it ({@link LibraryHints}).
 */
final class Reporter implements ErrorHandler {

  /** Where findings about the command line itself are reported: {@code pddls: error: ...}, as gcc does. */
  static final SourceSpan TOOL = new SourceSpan("pddls", 0, 0, 0, 0);

  static final int MAX_PER_FILE = 100;

  static final int LONG_WORD = 200;

  private static final Pattern WORD = Pattern.compile("[^\\s'\"]{" + (LONG_WORD + 1) + ",}");

  private final PrintWriter err;
  private final Set<String> printed = new HashSet<>();
  private final Map<String, Integer> perFile = new LinkedHashMap<>();
  private final Map<String, Integer> suppressed = new LinkedHashMap<>();
  private int errors;
  private int warnings;

  Reporter(PrintWriter err) {
    this.err = err;
  }

  @Override
  public void report(Diagnostic diagnostic) {
    String line = abbreviateWords(LibraryHints.forCommandLine(diagnostic).format());
    if (!printed.add(line)) {
      return;
    }
    if (diagnostic.severity() == Severity.WARNING) {
      warnings++;
    } else {
      errors++;
    }
    String file = diagnostic.span().file();
    if (perFile.merge(file, 1, Integer::sum) > MAX_PER_FILE) {
      suppressed.merge(file, 1, Integer::sum);
      return;
    }
    err.println(line);
    err.flush();
  }

  /** Says how many diagnostics of each file were counted but not printed. */
  void finish() {
    suppressed.forEach((file, n) -> err.println(
        Messages.abbreviate(file) + ": ... and " + n + " more diagnostic" + (n == 1 ? "" : "s")
            + " (the first " + MAX_PER_FILE + " are shown)"));
    suppressed.clear();
    err.flush();
  }

  static String abbreviateWords(String line) {
    if (line.length() <= LONG_WORD) {
      return line;
    }
    Matcher m = WORD.matcher(line);
    StringBuilder b = new StringBuilder();
    while (m.find()) {
      m.appendReplacement(b, Matcher.quoteReplacement(Messages.abbreviate(m.group())));
    }
    m.appendTail(b);
    return b.toString();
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
