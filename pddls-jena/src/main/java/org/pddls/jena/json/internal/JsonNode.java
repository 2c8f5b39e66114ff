package org.pddls.jena.json.internal;

import jakarta.json.JsonArray;
import jakarta.json.JsonObject;
import jakarta.json.JsonString;
import jakarta.json.JsonValue;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.SourceSpan;

/**
 * One JSON object being decoded: hands out its members by key, remembers which were read, and at the end
 * reports the keys nobody asked for. That is how unknown (misspelled) keys become errors without a second
 * list of allowed keys that could drift from the decoder.
 */
final class JsonNode {
  private final DecodeContext cx;
  private final JsonObject object;
  private final Set<String> read = new HashSet<>();

  JsonNode(DecodeContext cx, JsonObject object) {
    this.cx = cx;
    this.object = object;
  }

  SourceSpan span() {
    return cx.span(object);
  }

  boolean has(String key) {
    return object.containsKey(key);
  }

  /** The member, or null when absent ({@code null} in JSON counts as absent). */
  JsonValue get(String key) {
    read.add(key);
    JsonValue v = object.get(key);
    return v == null || v.getValueType() == JsonValue.ValueType.NULL ? null : v;
  }

  void ignore(String key) {
    read.add(key);
  }

  /** The string member, or null (reported when required). */
  String string(String key, boolean required) {
    JsonValue v = get(key);
    if (v == null) {
      if (required) {
        cx.error(span(), "json-missing-key", "missing \"" + key + "\"", "add \"" + key + "\": \"...\"");
      }
      return null;
    }
    if (v instanceof JsonString s) {
      return s.getString();
    }
    cx.error(cx.span(v, span()), "json-wrong-shape", "\"" + key + "\" must be a string", "write a JSON string");
    return null;
  }

  /** The string member checked as a token of the kind: null when absent (reported when required) or bad. */
  String token(String key, boolean required, Tokens.Kind kind) {
    String s = string(key, required);
    return s == null ? null : cx.checked(s, object.get(key), span(), kind);
  }

  /** The array member as a list (empty when absent); a non-array is reported. */
  List<JsonValue> array(String key) {
    JsonValue v = get(key);
    if (v == null) {
      return List.of();
    }
    if (v instanceof JsonArray a) {
      return new ArrayList<>(a);
    }
    cx.error(cx.span(v, span()), "json-wrong-shape", "\"" + key + "\" must be an array", "write a JSON array");
    return List.of();
  }

  /** The object member, or null (reported when required or when it is not an object). */
  JsonObject object(String key, boolean required) {
    JsonValue v = get(key);
    if (v == null) {
      if (required) {
        cx.error(span(), "json-missing-key", "missing \"" + key + "\"", "add \"" + key + "\": {...}");
      }
      return null;
    }
    if (v instanceof JsonObject o) {
      return o;
    }
    cx.error(cx.span(v, span()), "json-wrong-shape", "\"" + key + "\" must be an object", "write a JSON object");
    return null;
  }

  /** Reports every key that was not read. */
  void finish() {
    for (String key : object.keySet()) {
      if (!read.contains(key)) {
        cx.report(
            Diagnostic.error(cx.span(object.get(key), span()), "json-unknown-key", "unknown key \"" + key + "\"" + where(),
                "see pddl-json.schema.json for the keys of each kind"));
      }
    }
  }

  private String where() {
    JsonValue t = object.get(Keys.TYPE);
    return t instanceof JsonString s ? " in a " + s.getString() : "";
  }
}
