package org.pddls.jena.json;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import jakarta.json.Json;
import jakarta.json.JsonValue;
import java.io.StringReader;
import org.junit.jupiter.api.Test;

/** The one JSON writer: its two layouts, escaping, and misuse refused. */
class JsonWriterTest {

  @Test
  void containersAreOneMemberALineOrOneLine() {
    StringBuilder sb = new StringBuilder();
    JsonWriter w = JsonWriter.to(sb, 2);
    w.beginObject().key("a").value(1).key("list").beginArray();
    w.beginInlineObject().key("x").value("y").key("n").beginInlineArray().value(true).nullValue().end().end();
    w.end().key("empty").beginArray().end().end().finish();
    assertEquals("{\n  \"a\": 1,\n  \"list\": [\n    {\"x\": \"y\", \"n\": [true, null]}\n  ],\n  \"empty\": []\n}",
        sb.toString());
  }

  @Test
  void stringsAreEscapedAndReadBackEqual() {
    String odd = "q\"b\\s\n\r\t\u0001é";
    String text = JsonWriter.toText(Json.createObjectBuilder().add(odd, odd).add("d", 2.5).build(), false, 4);
    assertEquals("{\"q\\\"b\\\\s\\n\\r\\t\\u0001é\": \"q\\\"b\\\\s\\n\\r\\t\\u0001é\", \"d\": 2.5}\n", text);
    JsonValue back = Json.createReader(new StringReader(text)).readValue();
    assertEquals(odd, back.asJsonObject().getString(odd));
  }

  @Test
  void misuseIsRefused() {
    JsonWriter w = JsonWriter.to(new StringBuilder(), 2);
    w.beginObject();
    assertThrows(IllegalStateException.class, () -> w.value("no key"));
    JsonWriter open = JsonWriter.to(new StringBuilder(), 2);
    open.beginArray();
    assertThrows(IllegalStateException.class, open::finish);
    assertThrows(IllegalArgumentException.class, () -> JsonWriter.to(new StringBuilder(), 2).value(Double.NaN));
  }
}
