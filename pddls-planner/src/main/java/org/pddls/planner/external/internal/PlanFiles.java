package org.pddls.planner.external.internal;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

/**
 * Finds the plan a planner left: anytime configurations write {@code sas_plan.1}, {@code sas_plan.2},
 * ... each better than the one before, so the highest number wins; otherwise the file itself.
 */
public final class PlanFiles {

  private PlanFiles() {}

  public static Optional<Path> latest(Path base) {
    Path directory = base.toAbsolutePath().getParent();
    Pattern numbered = Pattern.compile(Pattern.quote(base.getFileName().toString()) + "\\.([0-9]+)");
    Path best = null;
    long bestNumber = -1;
    try (Stream<Path> files = Files.list(directory)) {
      for (Path file : (Iterable<Path>) files::iterator) {
        Matcher matcher = numbered.matcher(file.getFileName().toString());
        if (matcher.matches() && Files.isRegularFile(file)) {
          long number = Long.parseLong(matcher.group(1));
          if (number > bestNumber) {
            bestNumber = number;
            best = file;
          }
        }
      }
    } catch (IOException | NumberFormatException e) {
      // Fall through to the plain file.
    }
    if (best != null) {
      return Optional.of(best);
    }
    return Files.isRegularFile(base) ? Optional.of(base) : Optional.empty();
  }
}
