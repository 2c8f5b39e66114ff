package org.pddls.core.testing;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import org.junit.jupiter.api.Assumptions;

/**
 * The IPC corpus's MANIFEST.tsv: one row per domain/problem pair (tab-separated, header first, columns
 * {@code id category domain problem requirements ...}). The corpus lives outside the repository; its folder
 * comes from the System property {@code pddls.corpus} that surefire sets. The one reader of the manifest
 * for every module's tests.
 */
public final class CorpusManifest {

  public static final String PROPERTY = "pddls.corpus";

  /** The categories a classical planner handles: what the planners are compared on. */
  public static final Set<String> CLASSICAL =
      Set.of("strips", "typing", "negative-preconditions", "adl", "action-costs");

  /** One pair; {@code category} is the manifest's feature class (strips, typing, adl, numeric, ...). */
  public record Pair(String id, String category, Path domain, Path problem, List<String> requirements) {

    /** Display name for a dynamic test: id plus problem file, since an id has several problems. */
    public String displayName() {
      return id + "/" + problem.getFileName();
    }

    @Override
    public String toString() {
      return displayName();
    }
  }

  private final Path root;
  private final List<Pair> pairs;

  private CorpusManifest(Path root, List<Pair> pairs) {
    this.root = root;
    this.pairs = List.copyOf(pairs);
  }

  /** The manifest of the corpus named by {@code pddls.corpus}, or empty when it is unset or absent. */
  public static Optional<CorpusManifest> locate() {
    String dir = System.getProperty(PROPERTY);
    if (dir == null || dir.isBlank()) {
      return Optional.empty();
    }
    Path manifest = Path.of(dir).resolve("MANIFEST.tsv");
    return Files.isRegularFile(manifest) ? Optional.of(read(manifest)) : Optional.empty();
  }

  /** The manifest; aborts the calling test (skipped, saying why) where the corpus is absent. */
  public static CorpusManifest require() {
    Optional<CorpusManifest> manifest = locate();
    Assumptions.assumeTrue(manifest.isPresent(), () -> "the IPC corpus is absent: set -D" + PROPERTY
        + "=DIR to a folder with MANIFEST.tsv (now " + System.getProperty(PROPERTY) + ")");
    return manifest.get();
  }

  public static CorpusManifest read(Path manifest) {
    Path root = manifest.toAbsolutePath().getParent();
    List<String> lines;
    try {
      lines = Files.readAllLines(manifest, StandardCharsets.UTF_8);
    } catch (IOException e) {
      throw new UncheckedIOException("cannot read " + manifest, e);
    }
    List<Pair> pairs = new ArrayList<>();
    for (String line : lines.subList(Math.min(1, lines.size()), lines.size())) {
      if (line.isBlank()) {
        continue;
      }
      String[] cols = line.split("\t", -1);
      if (cols.length < 4) {
        throw new IllegalStateException(manifest + ": row with fewer than 4 columns: " + line);
      }
      List<String> requirements =
          cols.length > 4 && !cols[4].isBlank() ? Arrays.asList(cols[4].trim().split("\\s+")) : List.of();
      pairs.add(new Pair(cols[0], cols[1], root.resolve(cols[2]), root.resolve(cols[3]), requirements));
    }
    return new CorpusManifest(root, pairs);
  }

  public Path root() {
    return root;
  }

  public List<Pair> pairs() {
    return pairs;
  }

  public List<Pair> inCategories(Set<String> categories) {
    return pairs.stream().filter(p -> categories.contains(p.category())).toList();
  }

  /** The pair of a problem given by its path inside the corpus; aborts the calling test if it is not listed. */
  public Pair pair(String problem) {
    Path wanted = root.resolve(problem);
    Optional<Pair> found = pairs.stream().filter(p -> p.problem().equals(wanted)).findFirst();
    Assumptions.assumeTrue(found.isPresent(), () -> "not in the corpus manifest: " + problem);
    return found.get();
  }
}
