package org.pddls.resolver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.pddls.resolver.Inputs.added;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;

/**
 * A resolver kept warm answers a re-resolved scene from what it computed before, and a changed scene anew:
 * every answer equals a fresh resolver's.
 */
class WarmResolutionTest {

  private static final Domain DOMAIN = Inputs.domain(Inputs.scenario("pegs-and-holes", "domain.pddls"));
  private static final Problem SCENE = Inputs.problem(Inputs.scenario("pegs-and-holes", "problem.pddls"));
  /** The scene after the cylindrical pillar is taken away: no insertable fact is left to add. */
  private static final Problem WITHOUT_CYLINDER = Inputs.problem("without.pddls", """
      (define (problem example-problem)
        (:context available - uri:cril/action/available
          TriangularPillar_2 - uri:cril/demo2/TriangularPillar_2
          CylindricalHole_4 - uri:cril/demo2/CylindricalHole_4)
        (:domain example-ur5-domain)
        (:objects TriangularPillar_2 - pillar CylindricalHole_4 - hole)
        (:init (available TriangularPillar_2) (available CylindricalHole_4))
        (:goal (not (available CylindricalHole_4))))""");

  @Test
  void repeatedAndChangedScenesGiveAFreshResolversAnswers() {
    Resolver warm = resolver();
    Resolution first = resolve(warm, SCENE);
    for (int i = 0; i < 3; i++) {
      assertEquals(first, resolve(warm, SCENE), "again, call " + i);
    }
    Resolution changed = resolve(warm, WITHOUT_CYLINDER);
    assertEquals(resolve(resolver(), WITHOUT_CYLINDER), changed);
    assertEquals(List.of(), added(changed));
    assertEquals(List.of("(insertable CylindricalPillar_1 CylindricalHole_4)"), added(resolve(warm, SCENE)));
    assertEquals(first, resolve(warm, SCENE));
  }

  private static Resolver resolver() {
    return Inputs.resolver(Inputs.kb(Inputs.example("pegs-and-holes.ttl"), Inputs.example("pegs-and-holes-objects.ttl")));
  }

  private static Resolution resolve(Resolver r, Problem p) {
    return r.resolve(List.of(DOMAIN), p, null);
  }
}
