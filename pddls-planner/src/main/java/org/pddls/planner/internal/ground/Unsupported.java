package org.pddls.planner.internal.ground;

import org.pddls.core.model.DerivedPredicate;
import org.pddls.planner.UnsupportedFeatureException;

/** The refusals of the embedded planner, each naming the feature and a planner that plans it. */
final class Unsupported {

  private Unsupported() {}

  static UnsupportedFeatureException of(String feature, String what, String planner) {
    return new UnsupportedFeatureException(
        feature,
        "the embedded planner does not plan " + what + " (" + feature + "); use " + planner);
  }

  static UnsupportedFeatureException notStratified(DerivedPredicate rule) {
    String where = rule.span() != null && rule.span().isKnown() ? " at " + rule.span().label() : "";
    return new UnsupportedFeatureException(":derived-predicates", "the derived predicates are not stratified: '"
        + rule.predicate() + "' depends on its own negation through its rule" + where
        + "; no planner gives such rules a meaning: break the cycle of negations");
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
