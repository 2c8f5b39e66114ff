package org.pddls.planner.external.internal;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.function.Predicate;
import java.util.stream.Stream;

/**
 * The bytes of the regular files directly in a directory whose names pass a filter: what a planner has
 * written into its workspace that will be read.
 */
final class OutputSize {

  private OutputSize() {}

  static long of(Path directory, Predicate<String> counted) {
    long total = 0;
    try (Stream<Path> files = Files.list(directory)) {
      for (Path file : (Iterable<Path>) files::iterator) {
        if (!counted.test(file.getFileName().toString())) {
          continue;
        }
        try {
          BasicFileAttributes attributes = Files.readAttributes(file, BasicFileAttributes.class);
          if (attributes.isRegularFile()) {
            total += attributes.size();
          }
        } catch (IOException e) {
          // Deleted between the listing and the look: it holds nothing any more.
        }
      }
    } catch (IOException e) {
      return total;
    }
    return total;
  }
}
