package org.pddls.planner.external;

import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/** The IPC corpus (MANIFEST.tsv: id, category, domain, problem, ...), found via {@code pddls.corpus}. */
final class Corpus {

  record Entry(String id, String category, Path domain, Path problem) {
    @Override
    public String toString() {
      return id + "/" + problem.getFileName();
    }
  }

  private Corpus() {}

  static Path root() {
    String property = System.getProperty("pddls.corpus");
    assumeTrue(property != null && Files.isRegularFile(Path.of(property, "MANIFEST.tsv")),
        "the IPC corpus is not available (system property pddls.corpus=" + property + ")");
    return Path.of(property);
  }

  /** The entries whose problem path is one of {@code problems} (e.g. "ipc-1998--gripper-round-1-strips/instance-1.pddl"). */
  static List<Entry> entries(List<String> problems) {
    Path root = root();
    try {
      return Files.readAllLines(root.resolve("MANIFEST.tsv")).stream().skip(1)
          .map(line -> line.split("\t"))
          .filter(fields -> problems.contains(fields[3]))
          .map(fields -> new Entry(fields[0], fields[1], root.resolve(fields[2]), root.resolve(fields[3])))
          .toList();
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }
}
