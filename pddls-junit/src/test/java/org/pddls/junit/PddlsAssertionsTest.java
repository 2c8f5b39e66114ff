package org.pddls.junit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.pddls.junit.PddlsAssertions.assertEntailed;
import static org.pddls.junit.PddlsAssertions.assertNotResolvedFact;
import static org.pddls.junit.PddlsAssertions.assertPlanLength;
import static org.pddls.junit.PddlsAssertions.assertResolvedFact;
import static org.pddls.junit.PddlsAssertions.assertSolvable;
import static org.pddls.junit.PddlsAssertions.assertUnsolvable;

import java.nio.file.Files;
import org.junit.jupiter.api.Test;
import org.opentest4j.AssertionFailedError;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanStep;

/** Each assertion on the paper's pegs and holes, passing and failing, without the extension. */
class PddlsAssertionsTest {

  private static final String INSERTABLE = "(insertable CylindricalPillar_1 CylindricalHole_4)";

  @Test
  void solvableReturnsTheValidatedPlan() {
    Plan plan = assertSolvable(Fixtures.pegsAndHolesWithObjects());
    assertEquals(1, plan.length());
    assertEquals(PlanStep.of("pick-n-insert", "cylindricalpillar_1", "cylindricalhole_4").toString().toLowerCase(),
        plan.steps().get(0).toString().toLowerCase());
    assertPlanLength(Fixtures.pegsAndHolesWithObjects(), 1);
  }

  @Test
  void planLengthFailureGivesBothLengths() {
    AssertionFailedError e = assertThrows(AssertionFailedError.class,
        () -> assertPlanLength(Fixtures.pegsAndHolesWithObjects(), 3));
    assertEquals(3, e.getExpected().getValue());
    assertEquals(1, e.getActual().getValue());
    assertTrue(e.getMessage().contains("pick-n-insert"), e.getMessage());
  }

  @Test
  void withoutTheObjectsKnowledgeTheGoalIsUnreachable() {
    Scenario noSizes = Fixtures.pegsAndHoles().build();
    assertUnsolvable(noSizes);
    AssertionFailedError e = assertThrows(AssertionFailedError.class, () -> assertSolvable(noSizes));
    assertEquals("solvable", e.getExpected().getValue());
    String actual = (String) e.getActual().getValue();
    assertTrue(actual.startsWith("unsolvable: "), actual);
    assertTrue(actual.contains("unreachable goal literals: "), actual);
    assertTrue(actual.toLowerCase().contains("available cylindricalhole_4"), actual);
  }

  @Test
  void unsolvableFailsOnAPlanShowingIt() {
    AssertionFailedError e = assertThrows(AssertionFailedError.class,
        () -> assertUnsolvable(Fixtures.pegsAndHolesWithObjects()));
    assertEquals("unsolvable", e.getExpected().getValue());
    assertTrue(e.getActual().getStringRepresentation().startsWith("solvable: a plan of 1 steps"),
        e.getActual().getStringRepresentation());
  }

  @Test
  void resolvedAndEntailedFacts() {
    Scenario s = Fixtures.pegsAndHolesWithObjects();
    assertResolvedFact(s, INSERTABLE);
    assertResolvedFact(s, "(available   cylindricalpillar_1)");
    assertEntailed(s, INSERTABLE);
    assertNotResolvedFact(s, "(insertable TriangularPillar_2 CylindricalHole_4)");
  }

  @Test
  void anUnexpectedFactNamesItsProvenance() {
    AssertionFailedError e = assertThrows(AssertionFailedError.class,
        () -> assertNotResolvedFact(Fixtures.pegsAndHolesWithObjects(), INSERTABLE));
    assertTrue(e.getMessage().contains("added by rule"), e.getMessage());
    assertTrue(e.getActual().getStringRepresentation().contains("uri:cril/action/insertable"),
        e.getActual().getStringRepresentation());
  }

  @Test
  void aProblemFactIsResolvedButNotEntailed() {
    AssertionFailedError e = assertThrows(AssertionFailedError.class,
        () -> assertEntailed(Fixtures.pegsAndHolesWithObjects(), "(available CylindricalPillar_1)"));
    assertTrue(e.getMessage().contains("asserted in the problem"), e.getMessage());
    AssertionFailedError missing = assertThrows(AssertionFailedError.class,
        () -> assertResolvedFact(Fixtures.pegsAndHoles().build(), INSERTABLE));
    assertTrue(missing.getMessage().contains("the knowledge added nothing"), missing.getMessage());
  }

  @Test
  void scenariosFromTextAndBadInputWithPositions() throws Exception {
    String domain = Files.readString(Fixtures.scenario("pegs-and-holes", "domain.pddls"));
    Scenario fromText = Scenario.builder().domain(domain)
        .problem(Files.readString(Fixtures.scenario("pegs-and-holes", "problem.pddls")))
        .knowledge(Files.readString(Fixtures.example("pegs-and-holes.ttl")))
        .knowledge(Files.readString(Fixtures.example("pegs-and-holes-objects.ttl")))
        .build();
    assertPlanLength(fromText, 1);

    Scenario broken = Scenario.builder().name("broken").domain("(define (domain d) (:predicates (p ?x))")
        .problem(Files.readString(Fixtures.scenario("pegs-and-holes", "problem.pddls"))).build();
    AssertionFailedError e = assertThrows(AssertionFailedError.class, () -> assertSolvable(broken));
    assertTrue(e.getMessage().startsWith("scenario broken could not be resolved:\ndomain-1.pddls:1:"), e.getMessage());
    assertTrue(e.getMessage().contains("error: "), e.getMessage());
  }
}
