package org.pddls.jena.rdf.internal;

import org.apache.jena.riot.RiotException;
import org.apache.jena.riot.system.ErrorHandler;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.model.SourceSpan;

/** Jena RIOT's error reports as PDDLS diagnostics, with the line and column Jena gives. */
public final class RiotDiagnostics {
  private RiotDiagnostics() {}

  public static ErrorHandler to(DiagnosticCollector collector, String source) {
    return new ErrorHandler() {
      @Override
      public void warning(String message, long line, long col) {
        collector.report(Diagnostic.warning(at(source, line, col), "rdf-warning", message, ""));
      }

      @Override
      public void error(String message, long line, long col) {
        collector.report(Diagnostic.error(at(source, line, col), "rdf-syntax", message, "fix the RDF syntax here"));
        throw new RiotException(message);
      }

      @Override
      public void fatal(String message, long line, long col) {
        error(message, line, col);
      }
    };
  }

  /** After Jena gave up: report unless the handler above already did. */
  public static void failed(DiagnosticCollector collector, String source, RiotException e) {
    if (!collector.hasErrors()) {
      collector.report(Diagnostic.error(SourceSpan.at(source, 0, 0), "rdf-syntax",
          String.valueOf(e.getMessage()), "check that the input is well-formed"));
    }
  }

  private static SourceSpan at(String source, long line, long col) {
    return line > 0 ? SourceSpan.at(source, (int) line, (int) Math.max(col, 1)) : SourceSpan.at(source, 0, 0);
  }
}
