package org.pddls.junit;

import java.nio.file.Path;

/** The repository's shared scenarios and example knowledge. */
final class Fixtures {

  private Fixtures() {}

  static Path root() {
    String fixtures = System.getProperty("pddls.fixtures");
    Path p = fixtures != null ? Path.of(fixtures).resolve("../../..") : Path.of("..");
    return p.toAbsolutePath().normalize();
  }

  static Path scenario(String name, String file) {
    return root().resolve("src/test/resources/scenarios").resolve(name).resolve(file);
  }

  static Path example(String name) {
    return root().resolve("ontologies/examples").resolve(name);
  }

  /** The paper's pegs and holes: common sense plus the scene's objects. */
  static Scenario.Builder pegsAndHoles() {
    return Scenario.builder()
        .domain(scenario("pegs-and-holes", "domain.pddls"))
        .problem(scenario("pegs-and-holes", "problem.pddls"))
        .knowledge(example("pegs-and-holes.ttl"));
  }

  static Scenario pegsAndHolesWithObjects() {
    return pegsAndHoles().knowledge(example("pegs-and-holes-objects.ttl")).build();
  }
}
