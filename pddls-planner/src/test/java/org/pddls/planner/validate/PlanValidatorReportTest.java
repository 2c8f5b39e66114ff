package org.pddls.planner.validate;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.core.plan.PlanStep;
import org.pddls.planner.UnsupportedFeatureException;

/** The structured parts of a report, and the features the validator refuses. */
class PlanValidatorReportTest {

  @Test
  void aFailureNamesItsStepKindAndLiterals() {
    ValidationFailure failure = Domains.BLOCKS.validate("(pickup c a) (putdown c table) (pickup b c)")
        .failure().orElseThrow();
    assertEquals(FailureKind.PRECONDITION_FALSE, failure.kind());
    assertEquals(3, failure.stepNumber());
    assertEquals(Optional.of(PlanStep.of("pickup", "b", "c")), failure.step());
    assertEquals(List.of("(on b c)"), failure.falseLiterals());
  }

  @Test
  void aValidPlanReportsItsCostAndMetric() {
    ValidationReport report = Domains.TRUCKS.validate("(drive t1 p1 p2) (refuel t1) (drive t1 p2 p3) (double)");
    assertTrue(report.valid());
    assertEquals(4, report.appliedSteps());
    assertEquals(8.0, report.cost());
    assertEquals(23.0, report.metricValue().orElseThrow());
  }

  @Test
  void aFailedPlanReportsTheCostOfItsAppliedPrefix() {
    ValidationReport report = Domains.TRUCKS.validate("(drive t1 p1 p2) (refuel t1) (drive t1 p1 p2)");
    assertEquals(2, report.appliedSteps());
    assertEquals(4.0, report.cost());
    assertTrue(report.metricValue().isEmpty());
  }

  @Test
  void theGoalFailureHasNoStep() {
    ValidationFailure failure = Domains.BLOCKS.validate("").failure().orElseThrow();
    assertEquals(FailureKind.GOAL_NOT_SATISFIED, failure.kind());
    assertEquals(0, failure.stepNumber());
    assertTrue(failure.step().isEmpty());
  }

  @ParameterizedTest(name = "{0}")
  @CsvSource(delimiter = '|', value = {
      ":durative-actions | (:durative-action go :parameters () :duration (= ?duration 1) :condition () :effect (at end (p)))",
      ":derived-predicates | (:derived (p) (not (p)))",
      ":object-fluents | (:functions (holder) - object)",
  })
  void refusesWhatItDoesNotEvaluate(String feature, String structure) {
    InlineTask task = InlineTask.of("(define (domain d) (:requirements :adl :durative-actions :derived-predicates)"
        + " (:predicates (p))" + structure + ")", "(define (problem q) (:domain d) (:goal (p)))");
    UnsupportedFeatureException e = assertThrows(UnsupportedFeatureException.class, () -> task.validate(""));
    assertEquals(feature, e.feature());
  }
}
