package org.pddls.jena.json;

import jakarta.json.spi.JsonProvider;

/**
 * The one jakarta.json provider, for every module. {@code jakarta.json.Json}'s static methods look the provider up
 * with a ServiceLoader on every call (and make a new one, with new buffer pools), which made encoding a large
 * problem take seconds and a tenth of a warm service call; looking it up once does not. The provider is
 * thread-safe.
 */
public final class Jsons {
  private Jsons() {}

  public static final JsonProvider PROVIDER = JsonProvider.provider();
}
