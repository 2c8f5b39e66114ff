package org.pddls.server;

import jakarta.json.Json;
import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;

/** The paper's pegs-and-holes example, with scenes that contradict each other, as request bodies. */
final class Scenes {

  private Scenes() {}

  static Path fixtures() {
    return Paths.get(System.getProperty("pddls.fixtures", "../src/test/resources"));
  }

  static Path ontology(String file) {
    return fixtures().resolve("../../../ontologies/examples").resolve(file).normalize();
  }

  static String scenario(String name, String file) {
    return read(fixtures().resolve("scenarios").resolve(name).resolve(file));
  }

  static String read(Path p) {
    try {
      return Files.readString(p);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  /** The hole of the scene: its kind (CylindricalHole, TriangularHole) and size. */
  static String scene(String holeKind, double holeSize) {
    return "@prefix shapes: <uri:cril/shapes#> .\n"
        + "<uri:cril/demo2/CylindricalPillar_1> a shapes:CylindricalPillar ; shapes:size 2.0 .\n"
        + "<uri:cril/demo2/TriangularPillar_2> a shapes:TriangularPillar ; shapes:size 2.0 .\n"
        + "<uri:cril/demo2/CylindricalHole_4> a shapes:" + holeKind + " ; shapes:size " + holeSize + " .\n";
  }

  static JsonObject pegs(String scene) {
    JsonArrayBuilder knowledge = Json.createArrayBuilder();
    if (scene != null) {
      knowledge.add(Json.createObjectBuilder().add("format", "turtle").add("text", scene));
    }
    return Json.createObjectBuilder()
        .add("problem", scenario("pegs-and-holes", "problem.pddls"))
        .add("domains", Json.createArrayBuilder().add(scenario("pegs-and-holes", "domain.pddls")))
        .add("knowledge", knowledge)
        .add("format", "json")
        .build();
  }
}
