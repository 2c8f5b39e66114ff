package org.pddls.server.internal;

import jakarta.json.JsonObject;

/** {@code POST /resolve}, {@code /validate} and {@code /ask}: the CLI's commands, with JSON in and out. */
final class Operations {

  Answer run(String endpoint, JsonObject body, Warm warm, Call call) {
    return Answer.error(501, "unsupported", "not-implemented", endpoint + " is not implemented yet");
  }
}
