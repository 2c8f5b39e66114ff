package org.pddls.jena.json.internal;

import static org.pddls.jena.json.internal.Keys.*;

import jakarta.json.JsonValue;
import java.util.Map;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.*;

/**
 * PDDL-JSON to model, the inverse of {@link JsonEncoder}. Strict: an unknown key, a missing required key, a
 * value of the wrong shape or an unknown {@code @type} is an error at the value's line and column; decoding
 * goes on to find every error of the document (a bad part is left out), and the caller throws at the end.
 * The JSON-LD additions ({@code @context} and the two symbol tables) are accepted and ignored, so a
 * PDDL-JSON-LD file decodes as well. The constructs are read by {@link ModelDecoder} over {@link JsonNode}s.
 */
public final class JsonDecoder {
  private JsonDecoder() {}

  /** Returns the document, or null if it is too broken to build one; errors went to the handler. */
  public static PddlDocument decode(LocatedJson.Result json, String source, ErrorHandler handler) {
    return document(new DecodeContext(handler, json.spans(), source), json.root());
  }

  public static PddlDocument decode(JsonValue root, String source, ErrorHandler handler) {
    return document(new DecodeContext(handler, Map.of(), source), root);
  }

  private static PddlDocument document(DecodeContext cx, JsonValue root) {
    cx.root(root);
    JsonNode n = new JsonNode(cx, root);
    if (n.construct("a PDDL-JSON document") == null) {
      return null;
    }
    n.ignore(CONTEXT);
    n.ignore(INSTANCE_SYMBOLS);
    n.ignore(VOCABULARY_SYMBOLS);
    String kind = n.string(TYPE, false);
    if (kind == null) {
      kind = n.has(PROBLEM) ? Kind.PROBLEM : Kind.DOMAIN;
    }
    PddlDocument d;
    if (kind.equals(Kind.DOMAIN)) {
      d = ModelDecoder.domain(n);
    } else if (kind.equals(Kind.PROBLEM)) {
      d = ModelDecoder.problem(n);
    } else {
      cx.error(n.span(), "json-unknown-kind", "a document must be a pddl:Domain or a pddl:Problem, not " + kind,
          "set \"@type\" to \"pddl:Domain\" or \"pddl:Problem\"");
      return null;
    }
    n.finish();
    return d;
  }
}
