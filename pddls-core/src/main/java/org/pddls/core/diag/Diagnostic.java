package org.pddls.core.diag;

import java.util.Objects;
import org.pddls.core.model.SourceSpan;

/**
 * One finding about an input: severity, where, what, and what to do about it.
 *
 * @param code a stable, greppable identifier such as {@code undeclared-predicate}
 * @param hint what the user should do, or {@code ""}
 */
public record Diagnostic(Severity severity, SourceSpan span, String code, String message, String hint) {

  public Diagnostic {
    Objects.requireNonNull(severity, "severity");
    span = Objects.requireNonNullElse(span, SourceSpan.NONE);
    code = Objects.requireNonNullElse(code, "");
    message = Objects.requireNonNull(message, "message");
    hint = Objects.requireNonNullElse(hint, "");
  }

  public static Diagnostic error(SourceSpan span, String code, String message, String hint) {
    return new Diagnostic(Severity.ERROR, span, code, message, hint);
  }

  public static Diagnostic warning(SourceSpan span, String code, String message, String hint) {
    return new Diagnostic(Severity.WARNING, span, code, message, hint);
  }

  public static Diagnostic fatal(SourceSpan span, String code, String message, String hint) {
    return new Diagnostic(Severity.FATAL, span, code, message, hint);
  }

  /** gcc style: {@code FILE:LINE:COL: error: MESSAGE (hint)}, one line. */
  public String format() {
    StringBuilder sb = new StringBuilder();
    sb.append(span.label()).append(": ").append(severity.label()).append(": ").append(message);
    if (!hint.isEmpty()) {
      sb.append(" (").append(hint).append(')');
    }
    if (!code.isEmpty()) {
      sb.append(" [").append(code).append(']');
    }
    return sb.toString();
  }

  @Override
  public String toString() {
    return format();
  }
}
