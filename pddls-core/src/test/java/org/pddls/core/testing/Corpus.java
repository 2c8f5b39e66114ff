package org.pddls.core.testing;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;

/** The IPC corpus the tests sweep (System property {@code pddls.corpus}); tests skip, saying so, without it. */
public final class Corpus {
  private Corpus() {}

  /** A corpus file's name for a test's display: its path inside the corpus. */
  public static String name(Path file) {
    return Path.of(System.getProperty("pddls.corpus")).relativize(file).toString();
  }

  /** Every {@code .pddl} file of the corpus, sorted; aborts the calling test (skipped) where it is absent. */
  public static List<Path> pddlFiles() {
    String corpus = System.getProperty("pddls.corpus");
    Assumptions.assumeTrue(
        corpus != null && Files.isDirectory(Path.of(corpus)), "IPC corpus absent (pddls.corpus=" + corpus + ")");
    try (Stream<Path> walk = Files.walk(Path.of(corpus))) {
      return walk.filter(p -> p.toString().endsWith(".pddl")).sorted().toList();
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }
}
