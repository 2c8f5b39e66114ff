package org.pddls.planner;

/**
 * N pigeons into N - 1 holes: relaxed reachability does not prove it unsolvable, so every search runs through
 * its states; for 14 pigeons the C(27, 13) (about 20 million) of them take far longer than a minute, while
 * grounding its 182 actions is done at once.
 */
final class Pigeonhole {

  static final String DOMAIN = "(define (domain pigeonhole) (:requirements :strips :typing)"
      + " (:types pigeon hole) (:predicates (free ?h - hole) (placed ?p - pigeon) (unplaced ?p - pigeon))"
      + " (:action put :parameters (?p - pigeon ?h - hole) :precondition (and (unplaced ?p) (free ?h))"
      + "  :effect (and (placed ?p) (not (unplaced ?p)) (not (free ?h)))))";

  private Pigeonhole() {}

  static String problem(int pigeons) {
    StringBuilder objects = new StringBuilder();
    StringBuilder init = new StringBuilder();
    StringBuilder goal = new StringBuilder();
    for (int i = 0; i < pigeons; i++) {
      objects.append(" p").append(i);
      init.append(" (unplaced p").append(i).append(')');
      goal.append(" (placed p").append(i).append(')');
    }
    objects.append(" - pigeon");
    for (int i = 0; i < pigeons - 1; i++) {
      objects.append(" h").append(i);
      init.append(" (free h").append(i).append(')');
    }
    return "(define (problem ph) (:domain pigeonhole) (:objects" + objects + " - hole) (:init" + init
        + ") (:goal (and" + goal + ")))";
  }
}
