package org.pddls.jena.json.internal;

import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonException;
import jakarta.json.JsonObjectBuilder;
import jakarta.json.JsonValue;
import jakarta.json.stream.JsonLocation;
import jakarta.json.stream.JsonParser;
import jakarta.json.stream.JsonParsingException;
import java.io.Reader;
import java.util.ArrayDeque;
import java.util.Deque;
import java.util.HashSet;
import java.util.IdentityHashMap;
import java.util.Map;
import java.util.Set;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.SourceSpan;
import org.pddls.jena.json.Jsons;

/**
 * Reads JSON with the jakarta.json streaming parser into ordinary {@link JsonValue}s, remembering where each
 * object, array, string and number started, so that the decoder can point at the line and column of a
 * wrong value. Iterative (a stack, not recursion) with a nesting limit: deep input is an error, not a
 * stack overflow. Duplicate keys, which the tree API silently merges, are reported.
 */
public final class LocatedJson {
  /** The tree and the positions of its values (by identity; {@code true/false/null} have none). */
  public record Result(JsonValue root, Map<JsonValue, SourceSpan> spans) {
    public SourceSpan spanOf(JsonValue v, SourceSpan fallback) {
      SourceSpan s = v == null ? null : spans.get(v);
      return s == null ? fallback : s;
    }
  }

  private final String source;
  private final int maxDepth;
  private final ErrorHandler handler;
  private final Map<JsonValue, SourceSpan> spans = new IdentityHashMap<>();

  private LocatedJson(String source, int maxDepth, ErrorHandler handler) {
    this.source = source;
    this.maxDepth = maxDepth;
    this.handler = handler;
  }

  /** Returns null after reporting a fatal diagnostic for malformed JSON. */
  public static Result read(Reader in, String source, int maxDepth, ErrorHandler handler) {
    LocatedJson reader = new LocatedJson(source, maxDepth, handler);
    JsonValue root = reader.parse(in);
    return root == null ? null : new Result(root, reader.spans);
  }

  /** An object or array being built, with the key its next member goes under. */
  private static final class Frame {
    final JsonObjectBuilder object;
    final JsonArrayBuilder array;
    final SourceSpan span;
    final Set<String> keys = new HashSet<>();
    String key;

    Frame(JsonObjectBuilder object, JsonArrayBuilder array, SourceSpan span) {
      this.object = object;
      this.array = array;
      this.span = span;
    }
  }

  private JsonValue parse(Reader in) {
    Deque<Frame> stack = new ArrayDeque<>();
    JsonValue done = null;
    try (JsonParser p = Jsons.PROVIDER.createParser(in)) {
      while (p.hasNext()) {
        JsonParser.Event event = p.next();
        SourceSpan at = span(p.getLocation());
        JsonValue value = null;
        switch (event) {
          case START_OBJECT, START_ARRAY -> {
            if (stack.size() >= maxDepth) {
              fatal(at, "json-too-deep", "JSON nested deeper than " + maxDepth + " levels", "flatten the input");
              return null;
            }
            stack.push(
                event == JsonParser.Event.START_OBJECT
                    ? new Frame(Jsons.PROVIDER.createObjectBuilder(), null, at)
                    : new Frame(null, Jsons.PROVIDER.createArrayBuilder(), at));
          }
          case KEY_NAME -> {
            Frame f = stack.peek();
            f.key = p.getString();
            if (!f.keys.add(f.key)) {
              handler.report(
                  Diagnostic.error(at, "json-duplicate-key", "duplicate key \"" + f.key + "\"",
                      "write each key once per object"));
            }
          }
          case END_OBJECT -> {
            Frame f = stack.pop();
            value = f.object.build();
            spans.put(value, f.span);
          }
          case END_ARRAY -> {
            Frame f = stack.pop();
            value = f.array.build();
            spans.put(value, f.span);
          }
          case VALUE_STRING -> value = located(Jsons.PROVIDER.createValue(p.getString()), at);
          case VALUE_NUMBER -> value = located(Jsons.PROVIDER.createValue(p.getBigDecimal()), at);
          case VALUE_TRUE -> value = JsonValue.TRUE;
          case VALUE_FALSE -> value = JsonValue.FALSE;
          case VALUE_NULL -> value = JsonValue.NULL;
        }
        if (value != null) {
          Frame parent = stack.peek();
          if (parent == null) {
            done = value;
          } else if (parent.object != null) {
            parent.object.add(parent.key, value);
          } else {
            parent.array.add(value);
          }
        }
      }
    } catch (JsonParsingException e) {
      fatal(span(e.getLocation()), "json-syntax", "malformed JSON: " + e.getMessage(),
          "check brackets, commas and quotes near this position");
      return null;
    } catch (JsonException e) {
      fatal(SourceSpan.at(source, 0, 0), "json-syntax", "cannot read JSON: " + e.getMessage(),
          "check that the file is UTF-8 JSON");
      return null;
    }
    if (done == null) {
      fatal(SourceSpan.at(source, 0, 0), "json-empty", "no JSON value in the input", "write a JSON object");
    }
    return done;
  }

  private JsonValue located(JsonValue v, SourceSpan at) {
    spans.put(v, at);
    return v;
  }

  private SourceSpan span(JsonLocation l) {
    if (l == null || l.getLineNumber() < 0) {
      return SourceSpan.at(source, 0, 0);
    }
    return SourceSpan.at(source, (int) l.getLineNumber(), (int) Math.max(1, l.getColumnNumber()));
  }

  private void fatal(SourceSpan at, String code, String message, String hint) {
    handler.report(Diagnostic.fatal(at, code, message, hint));
  }
}
