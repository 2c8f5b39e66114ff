package org.pddls.jena.json.internal;

import jakarta.json.spi.JsonProvider;

/**
 * The one jakarta.json provider. {@code Jsons.PROVIDER.createObjectBuilder()} and friends look the provider up with a
 * ServiceLoader on every call, which made encoding a large problem take seconds; looking it up once does not.
 */
public final class Jsons {
  private Jsons() {}

  public static final JsonProvider PROVIDER = JsonProvider.provider();
}
