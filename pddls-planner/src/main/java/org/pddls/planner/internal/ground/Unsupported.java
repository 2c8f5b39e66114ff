package org.pddls.planner.internal.ground;

import org.pddls.planner.UnsupportedFeatureException;

/** The refusals of the embedded planner, each naming the feature and a planner that plans it. */
final class Unsupported {

  private Unsupported() {}

  static UnsupportedFeatureException of(String feature, String what, String planner) {
    return new UnsupportedFeatureException(
        feature,
        "the embedded planner does not plan " + what + " (" + feature + "); use " + planner);
  }

  static UnsupportedFeatureException derived() {
    return of(":derived-predicates", "derived predicates", "--planner fast-downward");
  }

  static UnsupportedFeatureException durative() {
    return of(":durative-actions", "durative actions or time", "a temporal planner with --planner command (e.g. OPTIC)");
  }

  static UnsupportedFeatureException preferences() {
    return of(":preferences", "preferences", "a PDDL3 planner with --planner command");
  }

  static UnsupportedFeatureException timedLiterals() {
    return of(":timed-initial-literals", "timed initial literals", "a temporal planner with --planner command");
  }

  static UnsupportedFeatureException constraints() {
    return of(":constraints", "trajectory constraints", "a PDDL3 planner with --planner command");
  }

  static UnsupportedFeatureException objectFluents() {
    return of(":object-fluents", "object fluents", "--planner enhsp or --planner fast-downward after compiling them away");
  }
}
