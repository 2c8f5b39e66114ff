package org.pddls.cli;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

/**
 * The JDKs installed on this machine, found by their {@code release} files: the one running the tests, those
 * named by the {@code pddls.it.jdks} property (homes separated by the path separator), then the usual places
 * ({@code /usr/lib/jvm}, {@code /opt}, {@code /usr/local/lib/jvm}, macOS's {@code JavaVirtualMachines}).
 */
final class InstalledJdks {

  /** A JDK home and its feature version (17, 25, ...). */
  record Jdk(Path home, int feature) {
    Path java() {
      return home.resolve("bin").resolve("java");
    }
  }

  private static final Pattern VERSION = Pattern.compile("(?m)^JAVA_VERSION=\"(\\d+)");

  private InstalledJdks() {}

  /** The first JDK whose feature version is in [min, max]. */
  static Optional<Jdk> find(int min, int max) {
    return candidates().stream().map(InstalledJdks::read).flatMap(Optional::stream)
        .filter(j -> j.feature() >= min && j.feature() <= max).findFirst();
  }

  private static List<Path> candidates() {
    List<Path> homes = new ArrayList<>();
    homes.add(Path.of(System.getProperty("java.home")));
    String configured = System.getProperty("pddls.it.jdks", "");
    for (String h : configured.split(java.io.File.pathSeparator)) {
      if (!h.isBlank()) {
        homes.add(Path.of(h));
      }
    }
    for (String parent : List.of("/usr/lib/jvm", "/opt", "/usr/local/lib/jvm", "/Library/Java/JavaVirtualMachines")) {
      Path p = Path.of(parent);
      if (Files.isDirectory(p)) {
        try (Stream<Path> children = Files.list(p)) {
          children.sorted().forEach(c -> {
            homes.add(c);
            homes.add(c.resolve("Contents").resolve("Home"));
          });
        } catch (IOException e) {
          throw new UncheckedIOException(e);
        }
      }
    }
    return homes;
  }

  private static Optional<Jdk> read(Path home) {
    Path release = home.resolve("release");
    if (!Files.isRegularFile(release) || !Files.isExecutable(home.resolve("bin").resolve("java"))) {
      return Optional.empty();
    }
    try {
      Matcher m = VERSION.matcher(Files.readString(release));
      return m.find() ? Optional.of(new Jdk(home, Integer.parseInt(m.group(1)))) : Optional.empty();
    } catch (IOException | NumberFormatException e) {
      return Optional.empty();
    }
  }
}
