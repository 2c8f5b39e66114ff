package org.pddls.core.conformance;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;

/**
 * The IPC corpus's MANIFEST.tsv: one row per domain/problem pair (tab-separated, header first, columns
 * {@code id category domain problem requirements ...}). The corpus lives outside the repository; its folder
 * comes from the System property {@code pddls.corpus} that surefire sets.
 */
final class CorpusManifest {

  static final String PROPERTY = "pddls.corpus";

  /** One pair; {@code category} is the manifest's feature class (strips, typing, adl, numeric, ...). */
  record Pair(String id, String category, Path domain, Path problem, List<String> requirements) {

    /** Display name for a dynamic test: id plus problem file, since an id has several problems. */
    String displayName() {
      return id + "/" + problem.getFileName();
    }
  }

  private final Path root;
  private final List<Pair> pairs;

  private CorpusManifest(Path root, List<Pair> pairs) {
    this.root = root;
    this.pairs = List.copyOf(pairs);
  }

  /** The manifest of the corpus named by {@code pddls.corpus}, or empty when it is unset or absent. */
  static Optional<CorpusManifest> locate() {
    String dir = System.getProperty(PROPERTY);
    if (dir == null || dir.isBlank()) {
      return Optional.empty();
    }
    Path manifest = Path.of(dir).resolve("MANIFEST.tsv");
    return Files.isRegularFile(manifest) ? Optional.of(read(manifest)) : Optional.empty();
  }

  static CorpusManifest read(Path manifest) {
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

  Path root() {
    return root;
  }

  List<Pair> pairs() {
    return pairs;
  }
}
