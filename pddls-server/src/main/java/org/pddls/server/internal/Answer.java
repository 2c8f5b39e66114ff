package org.pddls.server.internal;

import jakarta.json.JsonArray;
import jakarta.json.JsonObject;
import java.util.List;
import org.pddls.core.diag.Diagnostic;

/** An HTTP answer: status code and JSON body (the body's {@code status} names the outcome). */
public record Answer(int code, JsonObject body) {

  public String status() {
    return body.getString("status", "");
  }

  /** 422 {@code invalid} with the diagnostics as data. */
  public static Answer invalid(List<Diagnostic> diagnostics) {
    return new Answer(422, Jsons.object().add("status", "invalid")
        .add("diagnostics", Diagnostics.toJson(diagnostics)).build());
  }

  /** An error of the request itself (not of its documents), with a stable code. */
  public static Answer error(int code, String status, String errorCode, String message) {
    JsonArray diagnostics = Jsons.array().add(Jsons.object()
        .add("source", "request").add("line", 0).add("column", 0).add("severity", "error")
        .add("code", errorCode).add("message", message)).build();
    return new Answer(code, Jsons.object().add("status", status).add("diagnostics", diagnostics).build());
  }
}
