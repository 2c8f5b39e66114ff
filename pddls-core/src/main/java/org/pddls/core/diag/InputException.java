package org.pddls.core.diag;

import java.util.List;
import org.pddls.core.model.SourceSpan;

/**
 * Bad input: the diagnostics that stopped a stage, the first error's location in structured fields. The
 * message is the gcc-style text of every error and warning found in the pass, one per line.
 */
public class InputException extends PddlsException {

  private final List<Diagnostic> diagnostics;
  private final SourceSpan span;

  public InputException(List<Diagnostic> diagnostics) {
    super(render(diagnostics));
    this.diagnostics = List.copyOf(diagnostics);
    this.span =
        diagnostics.stream()
            .filter(d -> d.severity() != Severity.WARNING)
            .map(Diagnostic::span)
            .findFirst()
            .orElse(SourceSpan.NONE);
  }

  public InputException(Diagnostic diagnostic) {
    this(List.of(diagnostic));
  }

  private static String render(List<Diagnostic> diagnostics) {
    StringBuilder sb = new StringBuilder();
    for (Diagnostic d : diagnostics) {
      if (sb.length() > 0) {
        sb.append('\n');
      }
      sb.append(d.format());
    }
    return sb.toString();
  }

  public List<Diagnostic> diagnostics() {
    return diagnostics;
  }

  public List<Diagnostic> errors() {
    return diagnostics.stream().filter(d -> d.severity() != Severity.WARNING).toList();
  }

  public String file() {
    return span.file();
  }

  public int line() {
    return span.line();
  }

  public int column() {
    return span.column();
  }

  public int endLine() {
    return span.endLine();
  }

  public int endColumn() {
    return span.endColumn();
  }
}
