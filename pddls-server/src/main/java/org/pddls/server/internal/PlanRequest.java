package org.pddls.server.internal;

import jakarta.json.JsonArray;
import jakarta.json.JsonNumber;
import jakarta.json.JsonObject;
import jakarta.json.JsonString;
import jakarta.json.JsonValue;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * A {@code /plan} (or {@code /jobs}) body as read: the texts, the knowledge, the skill selection, the planner
 * and its search, the limit and the plan's format. {@link #read} answers a 400 for a body of the wrong shape.
 */
record PlanRequest(String problem, List<String> domains, List<Knowledge> knowledge, List<String> skills,
    boolean allSkills, String planner, String search, boolean optimal, Duration timeout, String format) {

  /** One piece of per-request scene knowledge. */
  record Knowledge(String format, String text) {}

  /** Thrown for a body of the wrong shape: the answer says which field. */
  static final class BadRequest extends RuntimeException {
    private final String code;

    BadRequest(String code, String message) {
      super(message);
      this.code = code;
    }

    Answer answer() {
      return Answer.error(400, "invalid", code, getMessage());
    }
  }

  static PlanRequest read(JsonObject body, Duration defaultTimeout, Duration maxTimeout) {
    String problem = text(body, "problem", true);
    List<String> domains = new ArrayList<>();
    if (body.containsKey("domains")) {
      for (JsonValue v : array(body, "domains")) {
        domains.add(string(v, "domains"));
      }
    }
    List<Knowledge> knowledge = knowledge(body);
    List<String> skills = new ArrayList<>();
    boolean all = false;
    JsonValue s = body.get("skills");
    if (s instanceof JsonString js) {
      switch (js.getString()) {
        case "all" -> all = true;
        case "relevant" -> { }
        default -> throw new BadRequest("bad-skills", "skills is \"relevant\", \"all\" or a list of IRIs");
      }
    } else if (s instanceof JsonArray a) {
      a.forEach(v -> skills.add(string(v, "skills")));
    } else if (s != null && s != JsonValue.NULL) {
      throw new BadRequest("bad-skills", "skills is \"relevant\", \"all\" or a list of IRIs");
    }
    String planner = body.containsKey("planner") ? text(body, "planner", false).toLowerCase(Locale.ROOT) : "embedded";
    String search = null;
    boolean optimal = false;
    JsonValue sv = body.get("search");
    if (sv instanceof JsonString ss) {
      search = ss.getString().toLowerCase(Locale.ROOT);
    } else if (sv instanceof JsonObject so) {
      search = so.containsKey("algorithm") ? text(so, "algorithm", false).toLowerCase(Locale.ROOT) : null;
      optimal = so.getBoolean("optimal", false);
    } else if (sv != null && sv != JsonValue.NULL) {
      throw new BadRequest("bad-search", "search is \"lama\", \"greedy\", \"wastar\" or \"astar\"");
    }
    Duration timeout = defaultTimeout;
    JsonValue t = body.get("timeout");
    if (t instanceof JsonNumber n) {
      double seconds = n.doubleValue();
      if (!(seconds > 0) || seconds > maxTimeout.toSeconds()) {
        throw new BadRequest("bad-timeout",
            "timeout is a number of seconds above 0 and at most " + maxTimeout.toSeconds());
      }
      timeout = Duration.ofMillis((long) Math.ceil(seconds * 1000));
    } else if (t != null && t != JsonValue.NULL) {
      throw new BadRequest("bad-timeout", "timeout is a number of seconds");
    }
    String format = body.containsKey("format") ? text(body, "format", false).toLowerCase(Locale.ROOT) : "jsonld";
    if (!List.of("jsonld", "json", "text").contains(format)) {
      throw new BadRequest("bad-format", "format is \"jsonld\", \"json\" or \"text\"");
    }
    return new PlanRequest(problem, domains, knowledge, skills, all, planner, search, optimal, timeout, format);
  }

  /** The body's {@code knowledge}: per-request scene knowledge, {@code [{"format", "text"}]}. */
  static List<Knowledge> knowledge(JsonObject body) {
    List<Knowledge> knowledge = new ArrayList<>();
    if (body.containsKey("knowledge")) {
      for (JsonValue v : array(body, "knowledge")) {
        if (!(v instanceof JsonObject k)) {
          throw new BadRequest("bad-knowledge", "each knowledge item is {\"format\": \"turtle\", \"text\": \"...\"}");
        }
        knowledge.add(new Knowledge(k.containsKey("format") ? text(k, "format", false) : null, text(k, "text", true)));
      }
    }
    return knowledge;
  }

  static String text(JsonObject o, String key, boolean required) {
    JsonValue v = o.get(key);
    if (v == null || v == JsonValue.NULL) {
      if (required) {
        throw new BadRequest("missing-field", "the body needs \"" + key + "\"");
      }
      return null;
    }
    return string(v, key);
  }

  private static String string(JsonValue v, String key) {
    if (v instanceof JsonString s) {
      return s.getString();
    }
    throw new BadRequest("bad-field", "\"" + key + "\" must be a string (or a list of strings)");
  }

  private static JsonArray array(JsonObject o, String key) {
    if (o.get(key) instanceof JsonArray a) {
      return a;
    }
    throw new BadRequest("bad-field", "\"" + key + "\" must be a list");
  }
}
