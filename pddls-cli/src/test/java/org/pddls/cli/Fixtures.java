package org.pddls.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;

/** The shared scenarios of the top-level src/test/resources (surefire passes its folder as pddls.fixtures). */
final class Fixtures {

  /** IBM's implementation's own inputs (tests that need them skip where the folder is absent). */
  static final Path PEER = Path.of(System.getProperty("pddls.peer", "../../shared/peer/ibm-pddls-demo2"));

  private Fixtures() {}

  static String ontology(String file) {
    return Fixtures.root().resolve("../../../ontologies/examples").resolve(file).normalize().toString();
  }

  /** The README's commands, by example name. */
  static List<String> example(String name) {
    return switch (name) {
      case "pegs-and-holes" -> List.of(
          "--domain", Fixtures.path("pegs-and-holes", "domain.pddls"),
          "--problem", Fixtures.path("pegs-and-holes", "problem.pddls"),
          "--kb", ontology("pegs-and-holes.ttl"), "--kb", ontology("pegs-and-holes-objects.ttl"));
      case "stacking" -> List.of(
          "--domain", Fixtures.path("stacking", "domain.pddls"),
          "--problem", Fixtures.path("stacking", "problem.pddls"),
          "--kb", ontology("stacking.ttl"));
      case "two-vendors" -> List.of(
          "--domain", Fixtures.path("two-vendors", "vendor-a-domain.pddls"),
          "--domain", Fixtures.path("two-vendors", "vendor-b-domain.pddls"),
          "--problem", Fixtures.path("two-vendors", "problem.pddls"),
          "--kb", ontology("two-vendors-alignment.ttl"));
      case "demo2" -> List.of(
          "--domain", PEER.resolve("demo2_domain.pddls").toString(),
          "--problem", PEER.resolve("demo2_problem.pddls").toString(),
          "--kb", PEER.resolve("hole_onto.ttl").toString(), "--kb", PEER.resolve("objects.ttl").toString());
      default -> throw new IllegalArgumentException(name);
    };
  }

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
