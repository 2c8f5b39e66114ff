package org.pddls.planner;

import java.util.Objects;

/**
 * A planner was asked to plan a problem that uses a feature it does not plan (derived predicates,
 * durative actions, preferences in the embedded planner). It names the feature so that the message can
 * point to a planner that does.
 */
public class UnsupportedFeatureException extends PlanningException {

  private final String feature;

  public UnsupportedFeatureException(String feature, String message) {
    super(message);
    this.feature = Objects.requireNonNull(feature, "feature");
  }

  /** The requirement-like name of the feature, e.g. {@code :durative-actions}. */
  public String feature() {
    return feature;
  }
}
