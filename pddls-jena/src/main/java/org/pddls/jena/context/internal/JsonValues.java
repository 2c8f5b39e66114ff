package org.pddls.jena.context.internal;

import jakarta.json.spi.JsonProvider;
import org.pddls.jena.json.Jsons;

/**
 * The one JSON provider: {@code jakarta.json.Json}'s static methods look the provider up through the
 * ServiceLoader on every call, which made translating 100 000 terms take seconds.
 */
final class JsonValues {

  static final JsonProvider JSON = Jsons.PROVIDER;

  private JsonValues() {}
}
