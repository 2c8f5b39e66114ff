package org.pddls.jena.conformance;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.apache.jena.rdf.model.Model;

/**
 * Runs every JSON-LD processor over a batch of files and compares each graph with the expected one
 * (isomorphism: same triples up to blank node labels). The result says, per processor, how many files gave
 * the expected graph, and lists the first differences; processors that are absent are listed with why.
 */
public final class GraphConformance {
  private GraphConformance() {}

  public record Result(Map<String, int[]> counts, List<String> failures, Map<String, String> skipped) {
    /** One line per processor, e.g. {@code pyld 212/212}, then the skipped ones. */
    public String summary(String what) {
      StringBuilder sb = new StringBuilder("JSON-LD conformance of " + what + ":");
      counts.forEach((name, c) -> sb.append(' ').append(name).append(' ').append(c[0]).append('/').append(c[1]));
      skipped.forEach((name, why) -> sb.append("; ").append(name).append(" skipped (").append(why).append(')'));
      return sb.toString();
    }
  }

  /** Compares every processor's graph of each file with {@code expected.get(file)}. */
  public static Result check(Map<Path, Model> expected, Path workDir) {
    Map<Path, java.util.function.Supplier<Model>> lazy = new LinkedHashMap<>();
    expected.forEach((file, model) -> lazy.put(file, () -> model));
    return checkLazily(lazy, workDir);
  }

  /** As {@link #check}, each expected graph made when it is compared (large batches). */
  public static Result checkLazily(Map<Path, java.util.function.Supplier<Model>> expected, Path workDir) {
    Map<String, String> skipped = new LinkedHashMap<>();
    Map<String, JsonLdProcessors.Outcome> outcomes =
        JsonLdProcessors.readAll(new ArrayList<>(expected.keySet()), workDir, skipped);
    Map<String, int[]> counts = new LinkedHashMap<>();
    List<String> failures = new ArrayList<>();
    outcomes.forEach((name, outcome) -> {
      int ok = 0;
      for (Map.Entry<Path, java.util.function.Supplier<Model>> e : expected.entrySet()) {
        java.util.function.Supplier<Model> made = outcome.graphs().get(e.getKey());
        if (made == null) {
          failures.add(name + " cannot read " + e.getKey().getFileName() + ": " + outcome.errors().get(e.getKey()));
          continue;
        }
        Model graph = made.get();
        Model want = e.getValue().get();
        if (graph.isIsomorphicWith(want)) {
          ok++;
        } else {
          failures.add(name + " gives another graph for " + e.getKey().getFileName() + " (" + graph.size()
              + " triples, expected " + want.size() + "; only in " + name + ": "
              + first(graph.difference(want)) + "; missing: " + first(want.difference(graph)) + ")");
        }
      }
      counts.put(name, new int[] {ok, expected.size()});
    });
    return new Result(counts, failures, skipped);
  }

  private static String first(Model m) {
    return m.isEmpty() ? "none" : m.listStatements().next().toString();
  }
}
