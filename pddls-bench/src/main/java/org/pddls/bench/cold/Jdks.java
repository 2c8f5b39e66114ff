package org.pddls.bench.cold;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

/** The java binary of an installed JDK of a feature-version range, found by the JDK's {@code release} file. */
final class Jdks {

  private static final Pattern VERSION = Pattern.compile("(?m)^JAVA_VERSION=\"(\\d+)");

  private Jdks() {}

  static Optional<Path> java(int min, int max) {
    List<Path> homes = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"))));
    for (String parent : List.of("/usr/lib/jvm", "/opt", "/usr/local/lib/jvm")) {
      try (Stream<Path> children = Files.list(Path.of(parent))) {
        children.sorted().forEach(homes::add);
      } catch (IOException e) {
        // no such folder here
      }
    }
    for (Path home : homes) {
      Path java = home.resolve("bin/java");
      try {
        Matcher m = VERSION.matcher(Files.readString(home.resolve("release")));
        if (Files.isExecutable(java) && m.find()) {
          int feature = Integer.parseInt(m.group(1));
          if (feature >= min && feature <= max) {
            return Optional.of(java);
          }
        }
      } catch (IOException | NumberFormatException e) {
        // not a JDK
      }
    }
    return Optional.empty();
  }
}
