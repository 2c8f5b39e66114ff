package org.pddls.server;

import jakarta.json.Json;
import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;

/**
 * The paper's pegs-and-holes example, with scenes that contradict each other, and the stacking example, as
 * request bodies. The fixtures are read from {@code pddls.fixtures} (the repository's
 * {@code src/test/resources}), by default from the module's parent.
 */
public final class Scenes {

  private Scenes() {}

  public static Path fixtures() {
    return Paths.get(System.getProperty("pddls.fixtures", "../src/test/resources"));
  }

  public static Path ontology(String file) {
    return fixtures().resolve("../../../ontologies/examples").resolve(file).normalize();
  }

  public static String scenario(String name, String file) {
    return read(fixtures().resolve("scenarios").resolve(name).resolve(file));
  }

  public static String read(Path p) {
    try {
      return Files.readString(p);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  /** The hole of the scene: its kind (CylindricalHole, TriangularHole) and size. */
  public static String scene(String holeKind, double holeSize) {
    return "@prefix shapes: <uri:cril/shapes#> .\n"
        + "<uri:cril/demo2/CylindricalPillar_1> a shapes:CylindricalPillar ; shapes:size 2.0 .\n"
        + "<uri:cril/demo2/TriangularPillar_2> a shapes:TriangularPillar ; shapes:size 2.0 .\n"
        + "<uri:cril/demo2/CylindricalHole_4> a shapes:" + holeKind + " ; shapes:size " + holeSize + " .\n";
  }

  public static JsonObject pegs(String scene) {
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

  /**
   * The mixed load: the paper's example under three scenes that contradict each other (the cylindrical hole,
   * the hole as a triangular one, a hole too small), each with the answer it must get, and the stacking
   * example (its answer: its first one).
   */
  public static List<LoadRun.Case> mixedLoad() {
    return List.of(
        new LoadRun.Case(pegs(scene("CylindricalHole", 3.0)), "pick-n-insert CylindricalPillar_1 CylindricalHole_4"),
        new LoadRun.Case(pegs(scene("TriangularHole", 3.0)), "pick-n-insert TriangularPillar_2 CylindricalHole_4"),
        new LoadRun.Case(pegs(scene("CylindricalHole", 1.0)), "unsolvable"),
        new LoadRun.Case(stacking(), null));
  }

  /** The stacking example: its plan is the same under every scene. */
  public static JsonObject stacking() {
    return Json.createObjectBuilder().add("problem", scenario("stacking", "problem.pddls"))
        .add("domains", Json.createArrayBuilder().add(scenario("stacking", "domain.pddls")))
        .add("format", "json").build();
  }

  /**
   * Pigeons into one hole fewer: relaxed reachability cannot prove it unsolvable, and the search space grows
   * as the binomials do, so a search runs until its limit.
   */
  public static JsonObject pigeonhole(int pigeons, double timeoutSeconds) {
    String domain = "(define (domain pigeonhole) (:requirements :strips :typing) (:types pigeon hole)\n"
        + " (:predicates (free ?h - hole) (placed ?p - pigeon) (unplaced ?p - pigeon))\n"
        + " (:action put :parameters (?p - pigeon ?h - hole)\n"
        + "  :precondition (and (unplaced ?p) (free ?h))\n"
        + "  :effect (and (placed ?p) (not (unplaced ?p)) (not (free ?h)))))\n";
    StringBuilder p = new StringBuilder("(define (problem ph) (:domain pigeonhole) (:objects");
    for (int i = 0; i < pigeons; i++) {
      p.append(" p").append(i);
    }
    p.append(" - pigeon");
    for (int i = 0; i < pigeons - 1; i++) {
      p.append(" h").append(i);
    }
    p.append(" - hole) (:init");
    for (int i = 0; i < pigeons; i++) {
      p.append(" (unplaced p").append(i).append(')');
    }
    for (int i = 0; i < pigeons - 1; i++) {
      p.append(" (free h").append(i).append(')');
    }
    p.append(") (:goal (and");
    for (int i = 0; i < pigeons; i++) {
      p.append(" (placed p").append(i).append(')');
    }
    p.append(")))");
    return Json.createObjectBuilder().add("problem", p.toString())
        .add("domains", Json.createArrayBuilder().add(domain)).add("timeout", timeoutSeconds).build();
  }
}
