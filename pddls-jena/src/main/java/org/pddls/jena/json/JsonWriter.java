package org.pddls.jena.json;

import jakarta.json.JsonArray;
import jakarta.json.JsonNumber;
import jakarta.json.JsonObject;
import jakarta.json.JsonString;
import jakarta.json.JsonValue;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayDeque;
import java.util.Deque;
import java.util.Locale;

/**
 * The one JSON writer of PDDLS: PDDL-JSON, PDDL-JSON-LD, plans and {@code resolution.jsonld} are all written
 * by it. Streaming (a document of any size is written piece by piece, in chunks of 64 KB to the
 * {@link Appendable}), deterministic (members in the order written) and in one layout: a container opened
 * with {@link #beginObject()}/{@link #beginArray()} puts each member on a line of its own, indented; one
 * opened with {@link #beginInlineObject()}/{@link #beginInlineArray()} is written on one line
 * ({@code {"a": 1, "b": [2, 3]}}), and so is everything inside it. Strings are escaped as RFC 8259 says
 * (quote, backslash, control characters; the rest as is, the text being UTF-8).
 *
 * <p>Not thread-safe. Misuse (a value without a key in an object, an unclosed container at {@link #finish})
 * is an {@link IllegalStateException}. {@link IOException}s of the appendable are {@link UncheckedIOException}s.
 */
public final class JsonWriter {
  private static final int CHUNK = 1 << 16;

  private final Appendable out;
  private final int indent;
  private final StringBuilder buffer = new StringBuilder(CHUNK + 1024);
  private final Deque<Frame> frames = new ArrayDeque<>();
  private String pendingKey;

  private static final class Frame {
    final boolean object;
    final boolean inline;
    int members;

    Frame(boolean object, boolean inline) {
      this.object = object;
      this.inline = inline;
    }
  }

  private JsonWriter(Appendable out, int indent) {
    this.out = out;
    this.indent = indent;
  }

  /** A writer whose line-per-member containers indent by {@code indent} spaces. */
  public static JsonWriter to(Appendable out, int indent) {
    return new JsonWriter(out, indent);
  }

  /** A value as text, ending in a newline: pretty (one member per line) or all on one line. */
  public static String toText(JsonValue value, boolean pretty, int indent) {
    StringBuilder sb = new StringBuilder();
    JsonWriter w = to(sb, indent);
    if (pretty) {
      w.value(value);
    } else {
      w.inlineValue(value);
    }
    w.finish();
    return sb.append('\n').toString();
  }

  public JsonWriter beginObject() {
    return begin(true, false);
  }

  public JsonWriter beginArray() {
    return begin(false, false);
  }

  public JsonWriter beginInlineObject() {
    return begin(true, true);
  }

  public JsonWriter beginInlineArray() {
    return begin(false, true);
  }

  /** Ends the innermost container. */
  public JsonWriter end() {
    Frame f = frames.pop();
    if (pendingKey != null) {
      throw new IllegalStateException("key " + pendingKey + " has no value");
    }
    if (!f.inline && f.members > 0) {
      newline();
    }
    buffer.append(f.object ? '}' : ']');
    flushIfFull();
    return this;
  }

  /** The key of the next value, in an object. */
  public JsonWriter key(String key) {
    Frame f = frames.peek();
    if (f == null || !f.object || pendingKey != null) {
      throw new IllegalStateException("a key belongs directly in an object: " + key);
    }
    pendingKey = key;
    return this;
  }

  public JsonWriter value(String s) {
    if (s == null) {
      return nullValue();
    }
    separate();
    string(s);
    return this;
  }

  public JsonWriter value(long n) {
    separate();
    buffer.append(n);
    return this;
  }

  /** A finite number, written without exponent where Java writes an integral value as one. */
  public JsonWriter value(double n) {
    if (!Double.isFinite(n)) {
      throw new IllegalArgumentException("JSON has no " + n);
    }
    separate();
    buffer.append(n == Math.rint(n) && Math.abs(n) < 1e15 ? Long.toString((long) n) : Double.toString(n));
    return this;
  }

  public JsonWriter value(boolean b) {
    separate();
    buffer.append(b);
    return this;
  }

  public JsonWriter nullValue() {
    separate();
    buffer.append("null");
    return this;
  }

  /** A tree, laid out like the containers it is written in (inline inside an inline container). */
  public JsonWriter value(JsonValue v) {
    return tree(v, frames.peek() != null && frames.peek().inline);
  }

  /** A tree, on one line. */
  public JsonWriter inlineValue(JsonValue v) {
    return tree(v, true);
  }

  /** Hands what is buffered to the appendable; at the end, checks that every container was closed. */
  public void finish() {
    if (!frames.isEmpty()) {
      throw new IllegalStateException(frames.size() + " containers are still open");
    }
    flush();
  }

  /** Hands what is buffered to the appendable. */
  public void flush() {
    try {
      out.append(buffer);
      buffer.setLength(0);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  private JsonWriter tree(JsonValue v, boolean inline) {
    if (v instanceof JsonObject o) {
      begin(true, inline);
      o.forEach((k, member) -> {
        key(k);
        tree(member, inline);
      });
      return end();
    }
    if (v instanceof JsonArray a) {
      begin(false, inline);
      a.forEach(item -> tree(item, inline));
      return end();
    }
    if (v instanceof JsonString s) {
      return value(s.getString());
    }
    if (v instanceof JsonNumber n) {
      separate();
      buffer.append(n.toString());
      return this;
    }
    if (v == JsonValue.TRUE || v == JsonValue.FALSE) {
      return value(v == JsonValue.TRUE);
    }
    return nullValue();
  }

  private JsonWriter begin(boolean object, boolean inline) {
    separate();
    Frame parent = frames.peek();
    frames.push(new Frame(object, inline || (parent != null && parent.inline)));
    buffer.append(object ? '{' : '[');
    return this;
  }

  /** Before a value: the comma, line break and indentation of its container, and its key. */
  private void separate() {
    Frame f = frames.peek();
    if (f == null) {
      return;
    }
    if (f.object && pendingKey == null) {
      throw new IllegalStateException("a value in an object needs a key");
    }
    if (f.members++ > 0) {
      buffer.append(',');
      if (f.inline) {
        buffer.append(' ');
      }
    }
    if (!f.inline) {
      newline();
    }
    if (pendingKey != null) {
      string(pendingKey);
      buffer.append(": ");
      pendingKey = null;
    }
    flushIfFull();
  }

  private void newline() {
    buffer.append('\n');
    int depth = 0;
    for (Frame f : frames) {
      if (!f.inline) {
        depth++;
      }
    }
    // A frame being closed was already popped; a member's line is one level deeper than its container's.
    buffer.append(" ".repeat(Math.max(0, depth) * indent));
  }

  private void flushIfFull() {
    if (buffer.length() >= CHUNK) {
      flush();
    }
  }

  private void string(String s) {
    buffer.append('"');
    int first = firstToEscape(s);
    if (first == s.length()) {
      // Most strings (names, IRIs) need no escape: appended whole, not a character at a time.
      buffer.append(s).append('"');
      return;
    }
    buffer.append(s, 0, first);
    for (int i = first; i < s.length(); i++) {
      char c = s.charAt(i);
      switch (c) {
        case '"' -> buffer.append("\\\"");
        case '\\' -> buffer.append("\\\\");
        case '\n' -> buffer.append("\\n");
        case '\r' -> buffer.append("\\r");
        case '\t' -> buffer.append("\\t");
        case '\b' -> buffer.append("\\b");
        case '\f' -> buffer.append("\\f");
        default -> {
          if (c < 0x20) {
            buffer.append(String.format(Locale.ROOT, "\\u%04x", (int) c));
          } else {
            buffer.append(c);
          }
        }
      }
    }
    buffer.append('"');
  }

  /** The index of the first character that needs an escape, or the length when none does. */
  private static int firstToEscape(String s) {
    for (int i = 0; i < s.length(); i++) {
      char c = s.charAt(i);
      if (c < 0x20 || c == '"' || c == '\\') {
        return i;
      }
    }
    return s.length();
  }
}
