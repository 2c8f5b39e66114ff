package org.pddls.jena.context.internal;

import jakarta.json.spi.JsonProvider;

/**
 * The one JSON provider: {@code jakarta.json.Json}'s static methods look the provider up through the
 * ServiceLoader on every call, which made translating 100 000 terms take seconds.
 */
final class JsonValues {

  static final JsonProvider JSON = JsonProvider.provider();

  private JsonValues() {}
}
