package org.pddls.server.internal;

import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import jakarta.json.JsonObjectBuilder;
import jakarta.json.JsonReader;
import jakarta.json.JsonString;
import jakarta.json.spi.JsonProvider;
import java.io.Reader;
import java.util.Collection;

/**
 * The server's one JSON provider. {@code jakarta.json.Json}'s static methods look the provider up with a
 * {@link java.util.ServiceLoader} scan of the class path on every call and make a new one (with new buffer
 * pools) each time: a tenth of a warm {@code /plan} call went there. The provider is thread-safe.
 */
final class Jsons {

  private static final JsonProvider PROVIDER = JsonProvider.provider();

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
