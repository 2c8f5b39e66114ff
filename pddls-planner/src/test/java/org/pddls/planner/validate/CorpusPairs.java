package org.pddls.planner.validate;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Assumptions;

/**
 * The domain/problem pairs of the corpus's MANIFEST.tsv ({@code id category domain problem ...}) in the
 * categories the validator is compared with VAL on. Aborts the calling test (skipped) without a corpus.
 */
final class CorpusPairs {
  static final Set<String> CLASSICAL = Set.of("strips", "typing", "negative-preconditions", "adl", "action-costs");

  record Pair(String id, String category, Path domain, Path problem) {
    String name() {
      return id + "/" + problem.getFileName();
    }

    String problemStem() {
      return problem.getFileName().toString().replaceFirst("\\.pddl$", "");
    }
  }

  private CorpusPairs() {}

  static List<Pair> inCategories(Set<String> categories) {
    String corpus = System.getProperty("pddls.corpus");
    Path manifest = corpus == null ? null : Path.of(corpus).resolve("MANIFEST.tsv");
    Assumptions.assumeTrue(manifest != null && Files.isRegularFile(manifest),
        "IPC corpus absent (pddls.corpus=" + corpus + "): no corpus plans to compare with VAL");
    List<String> lines;
    try {
      lines = Files.readAllLines(manifest, StandardCharsets.UTF_8);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
    List<Pair> pairs = new ArrayList<>();
    for (String line : lines.subList(1, lines.size())) {
      String[] cols = line.split("\t", -1);
      if (cols.length >= 4 && categories.contains(cols[1])) {
        Path root = manifest.getParent();
        pairs.add(new Pair(cols[0], cols[1], root.resolve(cols[2]), root.resolve(cols[3])));
      }
    }
    return pairs;
  }
}
