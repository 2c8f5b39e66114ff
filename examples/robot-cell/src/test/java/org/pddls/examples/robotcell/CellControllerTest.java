package org.pddls.examples.robotcell;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The control loop over the demonstration's changing scenes: each cycle's plan, by skill and object IRI. */
class CellControllerTest {

  private static final String INSERT = "<uri:cril/action/pick-n-insert>";

  private static String step(String pillar, String hole) {
    return INSERT + "(<uri:cril/demo2/" + pillar + ">, <uri:cril/demo2/" + hole + ">)";
  }

  @Test
  void replansAsTheSceneChanges() {
    CellController controller = CellController.of(Path.of("."));
    List<Scene> scenes = Scenes.demo();

    assertEquals(List.of(step("CylindricalPillar_1", "CylindricalHole_4")), controller.cycle(scenes.get(0)).steps());

    List<String> second = controller.cycle(scenes.get(1)).steps();
    assertEquals(2, second.size(), second::toString);
    assertEquals(true, second.contains(step("TriangularPillar_2", "TriangularHole_5")), second::toString);

    CellController.Cycle third = controller.cycle(scenes.get(2));
    assertFalse(third.solved(), "the second cylindrical pillar has no hole left");

    List<String> fourth = controller.cycle(scenes.get(3)).steps();
    assertEquals(2, fourth.size(), fourth::toString);
    assertEquals(true, fourth.contains(step("SquarePillar_3", "SquareHole_6")), fourth::toString);

    assertEquals(List.of(step("CylindricalPillar_1", "CylindricalHole_4")), controller.cycle(scenes.get(0)).steps(),
        "the first scene again: the earlier scenes' knowledge did not stay");
  }
}
