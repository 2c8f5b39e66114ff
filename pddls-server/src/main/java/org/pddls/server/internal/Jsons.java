package org.pddls.server.internal;

import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import jakarta.json.JsonObjectBuilder;
import jakarta.json.JsonReader;
import jakarta.json.JsonString;
import jakarta.json.spi.JsonProvider;
import java.io.Reader;
import java.util.Collection;

/** The server's JSON values, built by the project's one provider ({@link org.pddls.jena.json.Jsons}). */
final class Jsons {

  private static final JsonProvider PROVIDER = org.pddls.jena.json.Jsons.PROVIDER;

  private Jsons() {}

  static JsonObjectBuilder object() {
    return PROVIDER.createObjectBuilder();
  }

  static JsonObjectBuilder object(JsonObject from) {
    return PROVIDER.createObjectBuilder(from);
  }

  static JsonArrayBuilder array() {
    return PROVIDER.createArrayBuilder();
  }

  static JsonArrayBuilder array(Collection<?> values) {
    return PROVIDER.createArrayBuilder(values);
  }

  static JsonString string(String value) {
    return PROVIDER.createValue(value);
  }

  static JsonReader reader(Reader in) {
    return PROVIDER.createReader(in);
  }
}
