package org.pddls.jena.json.internal;

import jakarta.json.JsonArray;
import jakarta.json.JsonNumber;
import jakarta.json.JsonObject;
import jakarta.json.JsonString;
import jakarta.json.JsonValue;
import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.NumberLiteral;
import org.pddls.core.model.SourceSpan;

/**
 * One JSON value being decoded, errors at its line and column with {@code json-} codes. As a construct (an
 * object) it hands out its members by key, remembers which were read, and at the end reports the keys
 * nobody asked for. That is how unknown (misspelled) keys become errors without a second list of allowed
 * keys that could drift from the decoder.
 */
final class JsonNode implements DecodeNode {
  private final DecodeContext cx;
  private final JsonValue value;
  private final Set<String> read = new HashSet<>();

  JsonNode(DecodeContext cx, JsonValue value) {
    this.cx = cx;
    this.value = value;
  }

  @Override
  public SourceSpan span() {
    return cx.span(value);
  }

  @Override
  public DecodeNode construct(String what) {
    if (value instanceof JsonObject) {
      return this;
    }
    cx.error(span(), "json-wrong-shape", "expected " + what + " (a JSON object), found " + describe(value),
        "see pddl-json.schema.json");
    return null;
  }

  @Override
  public DecodeNode declaration(String kind, String what) {
    DecodeNode n = construct("a " + kind + " declaration");
    if (n != null) {
      n.expectKind(kind);
    }
    return n;
  }

  @Override
  public DecodeNode either() {
    DecodeNode n = construct("a type (a string, or a pddl:Either)");
    if (n != null) {
      n.expectKind(Keys.Kind.EITHER);
    }
    return n;
  }

  private JsonObject object() {
    return (JsonObject) value;
  }

  @Override
  public boolean has(String key) {
    return object().containsKey(key);
  }

  @Override
  public boolean present(String key) {
    return get(key) != null;
  }

  /** The member, or null when absent ({@code null} in JSON counts as absent). */
  JsonValue get(String key) {
    read.add(key);
    JsonValue v = object().get(key);
    return v == null || v.getValueType() == JsonValue.ValueType.NULL ? null : v;
  }

  /** Marks the key as read without decoding it. */
  void ignore(String key) {
    read.add(key);
  }

  @Override
  public DecodeNode member(String key) {
    JsonValue v = get(key);
    return v == null ? null : new JsonNode(cx, v);
  }

  @Override
  public List<DecodeNode> items(String key) {
    List<DecodeNode> out = new ArrayList<>();
    for (JsonValue v : array(key)) {
      out.add(new JsonNode(cx, v));
    }
    return out;
  }

  @Override
  public String string(String key, boolean required) {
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

  @Override
  public String token(String key, boolean required, Tokens.Kind kind) {
    String s = string(key, required);
    return s == null ? null : cx.checked(s, object().get(key), span(), kind);
  }

  @Override
  public String name(String key, boolean required) {
    return token(key, required, Tokens.Kind.NAME);
  }

  @Override
  public List<String> tokens(String key, Tokens.Kind kind) {
    List<String> out = new ArrayList<>();
    for (JsonValue v : array(key)) {
      if (v instanceof JsonString s) {
        String checked = cx.checked(s.getString(), v, span(), kind);
        if (checked != null) {
          out.add(checked);
        }
      } else {
        cx.error(cx.span(v, span()), "json-wrong-shape", "the items of \"" + key + "\" must be strings",
            "write JSON strings");
      }
    }
    return out;
  }

  @Override
  public List<String> names(String key) {
    return tokens(key, Tokens.Kind.NAME);
  }

  /** The array member as a list (empty when absent); a non-array is reported. */
  private List<JsonValue> array(String key) {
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

  @Override
  public boolean isSymbol() {
    return value instanceof JsonString;
  }

  @Override
  public String symbol() {
    return cx.checked(((JsonString) value).getString(), value, span(), Tokens.Kind.NAME);
  }

  /** A number is an object with {@code "@value"}: a string keeps its digits through JSON-LD. */
  @Override
  public boolean isNumber() {
    return value instanceof JsonObject o && o.containsKey(Keys.VALUE);
  }

  @Override
  public BigDecimal number() {
    expectKind(Keys.Kind.DECIMAL);
    BigDecimal d = decimalOf(get(Keys.VALUE), Keys.VALUE);
    finish();
    return d;
  }

  @Override
  public BigDecimal decimal(String key) {
    return decimalOf(get(key), key);
  }

  @Override
  public List<BigDecimal> decimals(String key) {
    List<BigDecimal> out = new ArrayList<>();
    for (JsonValue v : array(key)) {
      BigDecimal d = decimalOf(v, key);
      if (d != null) {
        out.add(d);
      }
    }
    return out;
  }

  private BigDecimal decimalOf(JsonValue v, String key) {
    if (v instanceof JsonString s) {
      Optional<BigDecimal> d = NumberLiteral.parseDecimal(s.getString());
      if (d.isPresent()) {
        return d.get();
      }
    }
    cx.error(cx.span(v), "json-wrong-shape", "\"" + key + "\" must be a decimal number written as a string",
        "write e.g. \"1.5\" (strings keep the digits exactly, through JSON-LD too)");
    return null;
  }

  @Override
  public Integer integer(String key) {
    JsonValue v = get(key);
    if (v == null) {
      return null;
    }
    if (v instanceof JsonNumber num && num.isIntegral()) {
      try {
        return num.intValueExact();
      } catch (ArithmeticException e) {
        // reported below
      }
    }
    cx.error(cx.span(v, span()), "json-wrong-shape", "\"" + key + "\" must be an integer", "write e.g. 10");
    return null;
  }

  @Override
  public String kind() {
    return string(Keys.TYPE, false);
  }

  @Override
  public String requiredKind() {
    return string(Keys.TYPE, true);
  }

  @Override
  public void expectKind(String expected) {
    String kind = string(Keys.TYPE, false);
    if (kind != null && !kind.equals(expected)) {
      cx.error(span(), "json-unknown-kind", "expected " + expected + " here, found " + kind,
          "write \"@type\": \"" + expected + "\" or leave it out");
    }
  }

  @Override
  public void unknownKind(String kind, String what, String expected) {
    if (kind != null) {
      cx.error(span(), "json-unknown-kind", "\"" + kind + "\" is not " + what, "expected " + expected);
    }
  }

  @Override
  public void badValue(String key, String value) {
    switch (key) {
      case Keys.FORM -> cx.error(span(), "json-bad-value",
          "\"" + key + "\" must be \"bare\", \"angle\" or \"quoted\", not \"" + value + "\"",
          "leave it out for a bare IRI");
      case Keys.WHEN -> cx.error(span(), "json-bad-value",
          "\"" + key + "\" must be \"at start\", \"at end\" or \"over all\", not \"" + value + "\"",
          "use one of the three PDDL time specifiers");
      default -> cx.error(span(), "json-bad-value", "\"" + key + "\" must be \"minimize\" or \"maximize\"",
          "write one of the two");
    }
  }

  @Override
  public void misplaced(Misplaced where, String key) {
    switch (where) {
      case ARGUMENT -> cx.error(span(), "json-wrong-shape", "an argument must be an object name, a pddl:Variable "
          + "or a pddl:FunctionTerm", "write numbers only where a numeric expression is expected");
      case TARGET -> cx.error(span(), "json-wrong-shape", "\"" + key + "\" must be a pddl:FunctionTerm",
          "write {\"@type\": \"pddl:FunctionTerm\", \"pddl:function\": ...}");
      case OPERAND -> cx.error(span(), "json-wrong-shape", "an arithmetic operand must be a numeric expression, "
          + "not an object or variable", "use a number, a function term or an arithmetic expression");
    }
  }

  @Override
  public void finish() {
    for (String key : object().keySet()) {
      if (!read.contains(key)) {
        cx.report(
            Diagnostic.error(cx.span(object().get(key), span()), "json-unknown-key",
                "unknown key \"" + key + "\"" + where(), "see pddl-json.schema.json for the keys of each kind"));
      }
    }
  }

  private String where() {
    JsonValue t = object().get(Keys.TYPE);
    return t instanceof JsonString s ? " in a " + s.getString() : "";
  }

  private static String describe(JsonValue v) {
    if (v == null) {
      return "nothing";
    }
    return switch (v.getValueType()) {
      case ARRAY -> "an array";
      case STRING -> "a string";
      case NUMBER -> "a number";
      case TRUE, FALSE -> "a boolean";
      case NULL -> "null";
      case OBJECT -> "an object";
    };
  }
}
