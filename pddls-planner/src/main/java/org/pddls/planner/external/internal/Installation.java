package org.pddls.planner.external.internal;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import java.util.function.Supplier;
import org.pddls.planner.PlanningException;

/**
 * Where an external planner was found and who said so, in the order the planners look: an explicit
 * path (the CLI's {@code --planner-path}), an environment variable, then what pip installed.
 */
public record Installation(Path path, String source) {

  /**
   * Locates a planner.
   *
   * @param explicit the path the user gave, or null
   * @param variable the environment variable to consult next
   * @param installed what pip installed, consulted last
   * @throws PlanningException when an explicit path or the variable names a missing file (a typo should
   *     not silently fall back to another planner)
   */
  public static Optional<Installation> locate(Path explicit, String variable, Supplier<Optional<Path>> installed) {
    if (explicit != null) {
      return Optional.of(existing(explicit, "the planner path"));
    }
    String value = System.getenv(variable);
    if (value != null && !value.isBlank()) {
      return Optional.of(existing(Path.of(value), "$" + variable));
    }
    return installed.get().filter(Files::isRegularFile).map(path -> new Installation(path, "pip"));
  }

  private static Installation existing(Path path, String source) {
    if (!Files.isRegularFile(path)) {
      throw new PlanningException(source + " names " + path + ", which is not a file");
    }
    return new Installation(path.toAbsolutePath(), source);
  }
}
