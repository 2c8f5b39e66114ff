package org.pddls.jena.json.internal;

import jakarta.json.JsonValue;
import java.util.Map;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.SourceSpan;

/** Where diagnostics go and where values were, for one decoding pass. */
final class DecodeContext {
  private final ErrorHandler handler;
  private final Map<JsonValue, SourceSpan> spans;
  private final SourceSpan whole;

  DecodeContext(ErrorHandler handler, Map<JsonValue, SourceSpan> spans, String source) {
    this.handler = handler;
    this.spans = spans;
    this.whole = SourceSpan.at(source, 0, 0);
  }

  SourceSpan span(JsonValue v) {
    return span(v, whole);
  }

  SourceSpan span(JsonValue v, SourceSpan fallback) {
    SourceSpan s = v == null ? null : spans.get(v);
    return s == null ? fallback : s;
  }

  void error(SourceSpan at, String code, String message, String hint) {
    handler.report(Diagnostic.error(at, code, message, hint));
  }

  void report(Diagnostic d) {
    handler.report(d);
  }
}
