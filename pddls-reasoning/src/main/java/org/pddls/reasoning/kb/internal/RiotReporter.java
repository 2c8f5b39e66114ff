package org.pddls.reasoning.kb.internal;

import org.apache.jena.riot.RiotException;
import org.apache.jena.riot.system.ErrorHandler;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.model.SourceSpan;

/** Jena RIOT's reports as diagnostics at the line and column RIOT gives; an error stops that document. */
final class RiotReporter implements ErrorHandler {

  private final DiagnosticCollector collector;
  private final String source;
  private final byte[] content;
  private boolean reported;

  RiotReporter(DiagnosticCollector collector, String source, byte[] content) {
    this.collector = collector;
    this.source = source;
    this.content = content;
  }

  @Override
  public void warning(String message, long line, long col) {
    collector.report(Diagnostic.warning(at(line, col), "rdf-warning", message, ""));
  }

  @Override
  public void error(String message, long line, long col) {
    reported = true;
    collector.report(Diagnostic.error(at(line, col), "rdf-syntax", message, "fix the syntax here"));
    throw new RiotException(message);
  }

  @Override
  public void fatal(String message, long line, long col) {
    error(message, line, col);
  }

  /** After RIOT gave up without calling this handler (e.g. a JSON-LD processing error). */
  void failed(RuntimeException e) {
    if (!reported) {
      reported = true;
      collector.report(
          Diagnostic.error(
              SourceSpan.at(source, 0, 0),
              "rdf-syntax",
              firstLine(e.getMessage()),
              "check that the file is well-formed in its syntax"));
    }
  }

  private SourceSpan at(long line, long col) {
    if (line <= 0) {
      return SourceSpan.at(source, 0, 0);
    }
    int[] at = LineEndPositions.remap(content, (int) line, (int) Math.max(col, 1));
    return SourceSpan.at(source, at[0], at[1]);
  }

  static String firstLine(String message) {
    if (message == null || message.isBlank()) {
      return "unreadable input";
    }
    String s = message.strip();
    int nl = s.indexOf('\n');
    return nl < 0 ? s : s.substring(0, nl);
  }
}
