package org.pddls.jena.context.internal;

import jakarta.json.JsonArray;
import jakarta.json.JsonObject;
import jakarta.json.JsonString;
import jakarta.json.JsonStructure;
import jakarta.json.JsonValue;
import java.net.URI;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashMap;
import java.util.HashSet;
import java.util.Map;
import java.util.List;
import java.util.Set;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.ContextReference;
import org.pddls.core.model.SourceSpan;

/**
 * Loads every context document a reference leads to, before the JSON-LD processor does, so that a refused,
 * missing or cyclic document is reported at the PDDLS reference that leads to it. The processor then finds
 * every document in the loader's cache. Also gathers the terms the documents define (for the
 * case-insensitive name match).
 */
final class ReferenceWalker {

  /** The longest chain of context documents the JSON-LD processor follows (Titanium's context overflow). */
  static final int MAX_CHAIN = 256;

  private final GuardedDocumentLoader loader;
  private final ErrorHandler handler;
  private final Set<String> terms = new HashSet<>();
  private final Map<String, Boolean> done = new HashMap<>();

  ReferenceWalker(GuardedDocumentLoader loader, ErrorHandler handler) {
    this.loader = loader;
    this.handler = handler;
  }

  /** A chain of context documents longer than the processor follows, at {@code at}; {@code where} says how far. */
  static Diagnostic chainTooLong(SourceSpan at, String where) {
    return Diagnostic.error(at, "context-chain-too-long", "the context references a chain of more than " + MAX_CHAIN
        + " context documents (the JSON-LD processor's limit)" + where, "merge the context documents into fewer");
  }

  /** True if the reference (already absolute) and everything below it loaded without a cycle. */
  boolean walk(ContextReference ref, String absoluteIri) {
    return visit(ref, absoluteIri, new ArrayDeque<>());
  }

  Set<String> terms() {
    return terms;
  }

  private boolean visit(ContextReference ref, String iri, Deque<String> path) {
    if (path.contains(iri)) {
      List<String> chain = new ArrayList<>(path);
      chain.add(iri);
      handler.report(
          Diagnostic.error(
              ref.document().span(),
              "context-cycle",
              "cyclic context references: " + String.join(" -> ", chain),
              "remove one of the references so that no context includes itself"));
      return false;
    }
    Boolean known = done.get(iri);
    if (known != null) {
      return known;
    }
    if (path.size() >= MAX_CHAIN) {
      // The JSON-LD processor refuses a longer chain anyway; stop here, before the walk's own recursion
      // (two frames a level) could run out of stack on thousands of chained documents.
      handler.report(chainTooLong(ref.document().span(), ", reaching " + iri));
      return false;
    }
    boolean ok = load(ref, iri, path);
    done.put(iri, ok);
    return ok;
  }

  private boolean load(ContextReference ref, String iri, Deque<String> path) {
    LoadResult r = loader.load(iri);
    if (!r.isOk()) {
      String via = path.isEmpty() ? "" : " (via " + String.join(" -> ", path) + ")";
      handler.report(
          Diagnostic.error(
              ref.document().span(),
              "context-unavailable",
              "cannot load context " + iri + via + ": " + r.failure(),
              r.hint()));
      return false;
    }
    JsonStructure json = r.document().getJsonContent().orElse(null);
    if (!(json instanceof JsonObject o) || !o.containsKey("@context")) {
      handler.report(
          Diagnostic.error(
              ref.document().span(),
              "context-not-a-context",
              "document " + iri + " has no top-level \"@context\"",
              "a context document is a JSON object {\"@context\": ...}"));
      return false;
    }
    path.addLast(iri);
    boolean ok = true;
    for (String nested : nestedReferences(o.get("@context"))) {
      String target;
      try {
        target = URI.create(iri).resolve(nested).toString();
      } catch (IllegalArgumentException e) {
        target = nested;
      }
      ok &= visit(ref, target, path);
    }
    path.removeLast();
    return ok;
  }

  private List<String> nestedReferences(JsonValue context) {
    List<String> out = new ArrayList<>();
    List<JsonValue> items = context instanceof JsonArray a ? a : List.of(context);
    for (JsonValue item : items) {
      if (item instanceof JsonString s) {
        out.add(s.getString());
      } else if (item instanceof JsonObject def) {
        for (String key : def.keySet()) {
          if (!key.startsWith("@")) {
            terms.add(key);
          }
        }
        if (def.get("@import") instanceof JsonString imp) {
          out.add(imp.getString());
        }
      }
    }
    return out;
  }
}
