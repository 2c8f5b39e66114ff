package org.pddls.bench.resolve;

import java.nio.file.Path;
import java.util.List;
import java.util.Set;

/**
 * The paper's examples, from the repository: scenario folders (src/test/resources/scenarios) and ontologies
 * (ontologies/examples). Their expected facts are the paper's: pegs and holes adds
 * {@code (insertable CylindricalPillar_1 CylindricalHole_4)} alone; stacking adds "nothing can be on top of the
 * pyramid" for each of the three objects (the pyramid is an object too; see stacking.ttl).
 */
public final class ScenarioCases {

  private ScenarioCases() {}

  public static List<ResolveCase> all(Path root) {
    Path scenarios = root.resolve("src/test/resources/scenarios");
    Path ontologies = root.resolve("ontologies/examples");
    return List.of(
        new ResolveCase("pegs-and-holes", 0,
            List.of(scenarios.resolve("pegs-and-holes/domain.pddls")),
            scenarios.resolve("pegs-and-holes/problem.pddls"),
            List.of(ontologies.resolve("pegs-and-holes.ttl"), ontologies.resolve("pegs-and-holes-objects.ttl")),
            Set.of(List.of("insertable", "CylindricalPillar_1", "CylindricalHole_4")), "the paper"),
        new ResolveCase("stacking", 0,
            List.of(scenarios.resolve("stacking/domain.pddls")),
            scenarios.resolve("stacking/problem.pddls"),
            List.of(ontologies.resolve("stacking.ttl")),
            Set.of(List.of("cannot-be-on-top-of", "book", "pyramid"),
                List.of("cannot-be-on-top-of", "box", "pyramid"),
                List.of("cannot-be-on-top-of", "pyramid", "pyramid")), "the paper (Pyramid ⊑ SharpHeadObject)"));
  }
}
