package org.pddls.planner;

/**
 * Plain PDDL stacking tasks of any size: N things on the table, the goal a tower of all of them (as
 * {@code src/test/resources/planning/stacking-300}, which the CLI's tests read).
 */
final class Stacking {

  static final String DOMAIN = """
      (define (domain stacking)
        (:requirements :strips :typing :negative-preconditions :equality)
        (:types thing)
        (:predicates (on ?x - thing ?y - thing) (on-table ?x - thing) (clear ?x - thing)
          (cannot-be-on-top-of ?x - thing ?y - thing))
        (:action put :parameters (?x - thing ?y - thing)
          :precondition (and (not (= ?x ?y)) (on-table ?x) (clear ?x) (clear ?y) (not (cannot-be-on-top-of ?x ?y)))
          :effect (and (on ?x ?y) (not (on-table ?x)) (not (clear ?y))))
        (:action take-off :parameters (?x - thing ?y - thing)
          :precondition (and (on ?x ?y) (clear ?x))
          :effect (and (on-table ?x) (clear ?y) (not (on ?x ?y)))))
      """;

  private Stacking() {}

  static String problem(int things) {
    StringBuilder p = new StringBuilder("(define (problem stacking-" + things + ") (:domain stacking)\n  (:objects");
    for (int i = 0; i < things; i++) {
      p.append(" t").append(i);
    }
    p.append(" - thing)\n  (:init");
    for (int i = 0; i < things; i++) {
      p.append(" (on-table t").append(i).append(") (clear t").append(i).append(')');
    }
    p.append(")\n  (:goal (and");
    for (int i = 0; i + 1 < things; i++) {
      p.append(" (on t").append(i).append(" t").append(i + 1).append(')');
    }
    return p.append(")))\n").toString();
  }
}
