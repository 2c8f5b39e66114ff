package org.pddls.examples.robotcell;

import java.util.List;

/** The demonstration: the paper's pegs-and-holes cell as its scene changes. */
public final class Scenes {

  private Scenes() {}

  private static CellObject o(String name, String kind, double size) {
    return new CellObject(name, kind, size);
  }

  public static List<Scene> demo() {
    return List.of(
        new Scene("a cylindrical pillar and a cylindrical hole", List.of(
            o("CylindricalPillar_1", "CylindricalPillar", 2.0),
            o("CylindricalHole_4", "CylindricalHole", 3.0))),
        new Scene("a triangular pillar arrives, and a triangular hole", List.of(
            o("CylindricalPillar_1", "CylindricalPillar", 2.0),
            o("TriangularPillar_2", "TriangularPillar", 2.0),
            o("CylindricalHole_4", "CylindricalHole", 3.0),
            o("TriangularHole_5", "TriangularHole", 5.0))),
        new Scene("the cylindrical hole is filled; a second cylindrical pillar waits", List.of(
            o("TriangularPillar_2", "TriangularPillar", 2.0),
            o("CylindricalPillar_7", "CylindricalPillar", 2.0),
            o("TriangularHole_5", "TriangularHole", 5.0))),
        new Scene("a new shape appears: a square pillar and a square hole", List.of(
            o("SquarePillar_3", "SquarePillar", 3.0),
            o("SquareHole_6", "SquareHole", 4.0),
            o("CylindricalPillar_7", "CylindricalPillar", 2.0),
            o("CylindricalHole_8", "CylindricalHole", 2.5))));
  }
}
