package org.pddls.core.plan;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class PlanTextTest {

  @Test
  void readsFastDownwardOutputWithItsCost() {
    Plan plan = PlanText.parse("(unstack b c)\n(put-down b)\n; cost = 2 (unit cost)\n", "sas_plan");
    assertEquals(List.of(PlanStep.of("unstack", "b", "c"), PlanStep.of("put-down", "b")), plan.steps());
    assertEquals(2.0, plan.cost().getAsDouble());
  }

  @Test
  void readsNumberedAndTimedStepsAsSequential() {
    Plan plan = PlanText.parse("0: (Move A B) [1]\n1.000: (stop)  ; done\n\n", "plan.txt");
    assertEquals(List.of(PlanStep.of("move", "a", "b"), PlanStep.of("stop")), plan.steps());
    assertTrue(plan.cost().isEmpty());
  }

  @Test
  void writesWhatItReads() {
    Plan plan = new Plan(List.of(PlanStep.of("insert", "CylindricalPillar_1", "CylindricalHole_4")),
        java.util.OptionalDouble.of(3.5));
    String text = PlanText.write(plan);
    assertEquals("(insert CylindricalPillar_1 CylindricalHole_4)\n; cost = 3.5\n", text);
    assertEquals(plan, PlanText.parse(text, "plan"));
  }

  @Test
  void unitCostPlansSayTheirLength() {
    assertEquals("(a)\n(b)\n; cost = 2 (unit cost)\n",
        PlanText.write(Plan.of(List.of(PlanStep.of("a"), PlanStep.of("b")))));
  }

  @Test
  void reportsEveryBadLineWithItsPosition() {
    PlanSyntaxException e = assertThrows(PlanSyntaxException.class,
        () -> PlanText.parse("(ok a)\nmove a b\n(ok b)\n  ()\n", "p.plan"));
    assertEquals(2, e.errors().size());
    assertEquals(2, e.errors().get(0).span().line());
    assertEquals(1, e.errors().get(0).span().column());
    assertEquals(4, e.errors().get(1).span().line());
    assertEquals(3, e.errors().get(1).span().column());
  }

  @ParameterizedTest(name = "rejects {0}")
  @CsvSource(delimiter = '|', value = {
    "(move a b",
    "move a b)",
    "(move a (b))",
    "(move a b) (stop)",
    "(-move a)",
  })
  void rejectsMalformedSteps(String line) {
    assertThrows(PlanSyntaxException.class, () -> PlanText.parse(line + "\n", "p"));
  }

  @Test
  void readsEveryNameTheParserReads() {
    Plan plan = PlanText.parse("(servir café 1st x.2)\n", "p");
    assertEquals(List.of("café", "1st", "x.2"), plan.steps().get(0).arguments());
  }
}
