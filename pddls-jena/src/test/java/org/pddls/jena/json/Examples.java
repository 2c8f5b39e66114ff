package org.pddls.jena.json;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.parser.PddlParser;

/**
 * The inputs every round trip is tested on: each domain and problem file of the IPC corpus's MANIFEST.tsv
 * (system property {@code pddls.corpus}), IBM's files in {@code ../peer/ibm-pddls-demo2} beside the
 * corpus, and the shared scenarios (system property {@code pddls.fixtures}). Absent sources give nothing;
 * tests say so.
 */
public final class Examples {
  private Examples() {}

  public static Path corpus() {
    String p = System.getProperty("pddls.corpus");
    return p == null ? null : Path.of(p);
  }

  public static boolean corpusPresent() {
    Path c = corpus();
    return c != null && Files.isRegularFile(c.resolve("MANIFEST.tsv"));
  }

  /** Every distinct domain and problem file of the corpus manifest, in manifest order. */
  public static List<Path> corpusFiles() {
    if (!corpusPresent()) {
      return List.of();
    }
    Set<Path> files = new LinkedHashSet<>();
    for (String[] cols : manifestRows()) {
      files.add(corpus().resolve(cols[2]));
      files.add(corpus().resolve(cols[3]));
    }
    return new ArrayList<>(files);
  }

  /**
   * The default subset for slow conversions: every domain file (where formulas and effects are) and the
   * first problem of each manifest category (problems are mostly long lists of facts).
   */
  public static List<Path> corpusSubset() {
    if (!corpusPresent()) {
      return List.of();
    }
    Set<Path> files = new LinkedHashSet<>();
    Set<String> categories = new LinkedHashSet<>();
    for (String[] cols : manifestRows()) {
      files.add(corpus().resolve(cols[2]));
      if (categories.add(cols[1])) {
        files.add(corpus().resolve(cols[3]));
      }
    }
    return new ArrayList<>(files);
  }

  /** IBM's inputs and the shared scenarios. */
  public static List<Path> exampleFiles() {
    List<Path> out = new ArrayList<>();
    if (corpus() != null) {
      out.addAll(pddlFiles(corpus().resolveSibling("peer").resolve("ibm-pddls-demo2")));
    }
    String fixtures = System.getProperty("pddls.fixtures");
    if (fixtures != null) {
      out.addAll(pddlFiles(Path.of(fixtures).resolve("scenarios")));
    }
    return out;
  }

  public static PddlDocument parse(Path file) {
    return PddlParser.create().parse(file, ErrorHandler.silent());
  }

  /** A short display name: the last two path elements. */
  public static String label(Path file) {
    int n = file.getNameCount();
    return n >= 2 ? file.subpath(n - 2, n).toString() : file.toString();
  }

  private static List<Path> pddlFiles(Path dir) {
    if (!Files.isDirectory(dir)) {
      return List.of();
    }
    try (Stream<Path> s = Files.walk(dir)) {
      return s.filter(p -> p.toString().endsWith(".pddl") || p.toString().endsWith(".pddls")).sorted().toList();
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  /** The manifest's rows (id, category, domain, problem, ...), header skipped, short rows dropped. */
  private static List<String[]> manifestRows() {
    try {
      List<String> lines = Files.readAllLines(corpus().resolve("MANIFEST.tsv"));
      return lines.subList(1, lines.size()).stream()
          .map(line -> line.split("\t"))
          .filter(cols -> cols.length >= 4)
          .toList();
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }
}
