package org.pddls.jena.json.internal;

import jakarta.json.JsonArray;
import jakarta.json.JsonObject;
import jakarta.json.JsonValue;
import java.util.IdentityHashMap;
import java.util.Map;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.SourceSpan;

/** Where diagnostics go and where values were, for one decoding pass. */
final class DecodeContext {
  private final ErrorHandler handler;
  private final Map<JsonValue, SourceSpan> spans;
  private final SourceSpan whole;
  private JsonValue root;
  // JSON pointers (RFC 6901) of the values, made on the first diagnostic that needs one.
  private Map<JsonValue, String> pointers;

  DecodeContext(ErrorHandler handler, Map<JsonValue, SourceSpan> spans, String source) {
    this.handler = handler;
    this.spans = spans;
    this.whole = SourceSpan.at(source, 0, 0);
  }

  void root(JsonValue root) {
    this.root = root;
  }

  SourceSpan span(JsonValue v) {
    return span(v, whole);
  }

  SourceSpan span(JsonValue v, SourceSpan fallback) {
    SourceSpan s = v == null ? null : spans.get(v);
    return s == null ? fallback : s;
  }

  /** The JSON pointer of a value of the document (by identity), or "" when unknown. */
  String pointer(JsonValue v) {
    if (pointers == null) {
      pointers = new IdentityHashMap<>();
      if (root != null) {
        index(root, "");
      }
    }
    String p = pointers.get(v);
    return p == null ? "" : p.isEmpty() ? "/" : p;
  }

  private void index(JsonValue v, String at) {
    // Iterative over objects' and arrays' members would need a stack of pairs; the decoder's nesting limit
    // bounds this recursion.
    pointers.put(v, at);
    if (v instanceof JsonObject o) {
      o.forEach((k, member) -> index(member, at + "/" + k.replace("~", "~0").replace("/", "~1")));
    } else if (v instanceof JsonArray a) {
      for (int i = 0; i < a.size(); i++) {
        index(a.get(i), at + "/" + i);
      }
    }
  }

  /**
   * The string if it is a token of the kind, else null after a {@code json-bad-name} error at the value's
   * position and JSON pointer.
   */
  String checked(String s, JsonValue at, SourceSpan fallback, Tokens.Kind kind) {
    if (Tokens.isValid(kind, s)) {
      return s;
    }
    String pointer = pointer(at);
    error(span(at, fallback), "json-bad-name",
        Tokens.quote(s) + (pointer.isEmpty() ? "" : " at " + pointer) + " is not " + kind.description(),
        "PDDL text would not keep it as one token; rename it");
    return null;
  }

  void error(SourceSpan at, String code, String message, String hint) {
    handler.report(Diagnostic.error(at, code, message, hint));
  }

  void report(Diagnostic d) {
    handler.report(d);
  }
}
