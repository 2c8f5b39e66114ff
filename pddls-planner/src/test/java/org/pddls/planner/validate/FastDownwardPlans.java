package org.pddls.planner.validate;

import org.pddls.core.testing.CorpusManifest;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import org.pddls.core.testing.ExternalTools;
import org.pddls.core.testing.ExternalToolsRun;

/**
 * Plans for corpus pairs from Fast Downward lama-first, cached under the module's build folder
 * ({@code <build>/validate-plans/<id>/<problem>.plan}, or {@code .none} when it found none in 30 s),
 * so that only the first run pays for the planner.
 */
final class FastDownwardPlans {
  private static final Duration WALL = Duration.ofSeconds(90);

  private FastDownwardPlans() {}

  static Path cache() {
    return Path.of(System.getProperty("pddls.build.dir", "target")).resolve("validate-plans");
  }

  /** The cached plan file, if Fast Downward found one; runs it when nothing is cached and it is installed. */
  static Optional<Path> planFor(CorpusManifest.Pair pair) throws IOException {
    Path dir = cache().resolve(pair.id());
    Path plan = dir.resolve(problemStem(pair) + ".plan");
    Path none = dir.resolve(problemStem(pair) + ".none");
    if (Files.isRegularFile(plan)) {
      return Optional.of(plan);
    }
    if (Files.isRegularFile(none)) {
      return Optional.empty();
    }
    Optional<Path> driver = ExternalTools.fastDownward();
    if (driver.isEmpty()) {
      return Optional.empty();
    }
    Files.createDirectories(dir);
    Path work = Files.createTempDirectory("pddls-fd-");
    try {
      ExternalToolsRun run = ExternalToolsRun.run(List.of(ExternalTools.python(), driver.get().toString(),
          "--alias", "lama-first", "--search-time-limit", "30s", pair.domain().toString(),
          pair.problem().toString()), work, WALL);
      Path found = work.resolve("sas_plan");
      if (run.succeeded() && Files.isRegularFile(found)) {
        Files.copy(found, plan);
        return Optional.of(plan);
      }
      Files.writeString(none, run.tail(5), StandardCharsets.UTF_8);
      return Optional.empty();
    } finally {
      ExternalToolsRun.deleteTree(work);
    }
  }

  private static String problemStem(CorpusManifest.Pair pair) {
    return pair.problem().getFileName().toString().replaceFirst("\\.pddl$", "");
  }
}
