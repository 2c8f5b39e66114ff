package org.pddls.server.internal;

import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import java.util.List;
import java.util.Locale;
import java.util.ServiceLoader;
import org.pddls.planner.PlannerProvider;
import org.pddls.planner.PlannerRegistry;

/** {@code GET /planners}: each planner a request may choose, the PDDL requirements it takes, and its limits. */
final class PlannerManifest {

  private static final List<String> CLASSICAL = List.of(":strips", ":typing", ":negative-preconditions",
      ":disjunctive-preconditions", ":equality", ":existential-preconditions", ":universal-preconditions",
      ":quantified-preconditions", ":conditional-effects", ":adl");

  private PlannerManifest() {}

  static JsonObject json(long maxMemory, long maxTimeoutSeconds, long defaultTimeoutSeconds) {
    JsonArrayBuilder planners = Jsons.array();
    planners.add(entry("embedded", "built in: lama-first's search (lama, the default), greedy best-first with h_FF (greedy),"
            + " weighted A* (wastar),"
            + " A* (astar, or optimal); every plan validated", concat(CLASSICAL, ":derived-predicates", ":action-costs"),
        List.of(":durative-actions", ":object-fluents", ":timed-initial-literals", ":preferences", ":constraints"),
        List.of("lama", "greedy", "wastar", "astar"), maxMemory, maxTimeoutSeconds, defaultTimeoutSeconds));
    planners.add(entry("fast-downward", "Fast Downward, when installed on the server (pip install up-fast-downward)",
        concat(CLASSICAL, ":derived-predicates", ":action-costs"),
        List.of(":durative-actions", ":numeric-fluents", ":object-fluents"), List.of(), -1, maxTimeoutSeconds,
        defaultTimeoutSeconds));
    planners.add(entry("enhsp", "ENHSP, when installed on the server (pip install up-enhsp)",
        concat(CLASSICAL, ":numeric-fluents", ":action-costs"), List.of(":durative-actions", ":object-fluents"),
        List.of(), -1, maxTimeoutSeconds, defaultTimeoutSeconds));
    for (PlannerProvider provider : ServiceLoader.load(PlannerProvider.class)) {
      if (!PlannerRegistry.builtInNames().contains(provider.name().toLowerCase(Locale.ROOT))) {
        planners.add(entry(provider.name(), "installed on the server (a planner provider on its class path)",
            List.of(), List.of(), List.of(), -1, maxTimeoutSeconds, defaultTimeoutSeconds));
      }
    }
    return Jsons.object().add("planners", planners).build();
  }

  private static JsonObject entry(String name, String description, List<String> supports, List<String> refuses,
      List<String> searches, long maxMemory, long maxTimeout, long defaultTimeout) {
    var limits = Jsons.object().add("default_timeout_s", defaultTimeout).add("max_timeout_s", maxTimeout);
    if (maxMemory > 0) {
      limits.add("max_memory_bytes", maxMemory);
    }
    return Jsons.object().add("name", name).add("description", description)
        .add("requirements", Jsons.array(supports)).add("refuses", Jsons.array(refuses))
        .add("search", Jsons.array(searches)).add("limits", limits).build();
  }

  private static List<String> concat(List<String> base, String... more) {
    return java.util.stream.Stream.concat(base.stream(), java.util.Arrays.stream(more)).toList();
  }
}
