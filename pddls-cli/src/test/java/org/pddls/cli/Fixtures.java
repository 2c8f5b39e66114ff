package org.pddls.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;

/** The shared scenarios of the top-level src/test/resources (surefire passes its folder as pddls.fixtures). */
final class Fixtures {

  private Fixtures() {}

  static Path root() {
    String configured = System.getProperty("pddls.fixtures");
    Path root = configured != null ? Paths.get(configured) : Paths.get("..", "src", "test", "resources");
    if (!Files.isDirectory(root.resolve("scenarios"))) {
      throw new IllegalStateException("shared fixtures not found at " + root.toAbsolutePath());
    }
    return root;
  }

  static Path scenario(String name, String file) {
    return root().resolve("scenarios").resolve(name).resolve(file);
  }

  static String path(String name, String file) {
    return scenario(name, file).toString();
  }
}
