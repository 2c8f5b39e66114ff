package org.pddls.examples.robotcell;

import static org.pddls.junit.PddlsAssertions.assertEntailed;
import static org.pddls.junit.PddlsAssertions.assertNotResolvedFact;
import static org.pddls.junit.PddlsAssertions.assertPlanLength;
import static org.pddls.junit.PddlsAssertions.assertUnsolvable;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.pddls.junit.PddlsExtension;
import org.pddls.junit.Scenario;

/** The skill library's scenarios, as a user's project tests them with pddls-junit. */
@ExtendWith(PddlsExtension.class)
class SkillLibraryTest {

  private static Scenario scene(String name) {
    return Scenario.builder()
        .domain(Path.of("src/main/pddls/domain.pddls"))
        .problem(Path.of("src/test/pddls/" + name + ".pddls"))
        .knowledge(Path.of("src/main/knowledge/commonsense.ttl"))
        .knowledge(Path.of("src/test/knowledge/" + name + ".ttl"))
        .build();
  }

  @Test
  void theFirstSceneTakesOneInsertion() {
    assertPlanLength(scene("first-scene"), 1);
    assertEntailed(scene("first-scene"), "(insertable CylindricalPillar_1 CylindricalHole_4)");
  }

  @Test
  void aPillarWithoutAFittingHoleCannotBeInserted() {
    assertNotResolvedFact(scene("pillar-without-hole"), "(insertable CylindricalPillar_7 TriangularHole_5)");
    assertUnsolvable(scene("pillar-without-hole"));
  }
}
