package org.pddls.planner.validate;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanStep;

/**
 * Thousands of objects and steps: a walk along a chain whose every step reads a quantifier
 * (guarded: it ranges over the facts of one predicate, not over the objects).
 */
class PlanValidatorScaleTest {
  private static final int PLACES = 3000;

  @Test
  void aLongPlanOnManyObjectsIsQuick() {
    StringBuilder objects = new StringBuilder();
    StringBuilder init = new StringBuilder("(at n0) ");
    List<PlanStep> steps = new ArrayList<>();
    for (int i = 0; i < PLACES; i++) {
      objects.append(" n").append(i);
      if (i + 1 < PLACES) {
        init.append("(road n").append(i).append(" n").append(i + 1).append(") ");
        steps.add(PlanStep.of("walk", "n" + i, "n" + (i + 1)));
      }
    }
    InlineTask task = InlineTask.of("""
        (define (domain walk) (:requirements :typing :adl)
          (:types place)
          (:predicates (at ?p - place) (road ?a ?b - place) (seen ?p - place) (closed ?a ?b - place))
          (:action walk :parameters (?a ?b - place)
            :precondition (and (at ?a) (road ?a ?b) (not (exists (?c - place) (and (closed ?c ?b) (road ?c ?b)))))
            :effect (and (not (at ?a)) (at ?b) (seen ?b)
                         (forall (?c - place) (when (road ?c ?a) (seen ?c))))))
        """, "(define (problem long) (:domain walk) (:objects" + objects + " - place) (:init " + init
        + ") (:goal (and (at n" + (PLACES - 1) + ") (forall (?p - place) (imply (road ?p n" + (PLACES - 1)
        + ") (seen ?p))))))");
    long start = System.nanoTime();
    ValidationReport report = PlanValidator.create().validate(task.domain(), task.problem(), Plan.of(steps));
    long millis = (System.nanoTime() - start) / 1_000_000;
    assertTrue(report.valid(), report.describe());
    assertEquals(PLACES - 1, report.appliedSteps());
    assertTrue(millis < 10_000, "took " + millis + " ms");
  }
}
