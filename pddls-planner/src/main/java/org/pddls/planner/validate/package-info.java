/**
 * The plan validator: replays a sequential plan on the lifted model of a domain and problem, with no
 * grounding, and reports the first step that fails and why, or that the plan is valid and what it costs.
 *
 * <p>It is deliberately independent of the embedded planner's grounder, so that it gives a second
 * opinion on the planner's plans. Supported: STRIPS, typing (hierarchies, {@code either}), negative
 * preconditions, equality, ADL formulas (or, imply, exists, forall), conditional and universal effects,
 * numeric fluents (comparisons, assign, increase, decrease, scale-up, scale-down), action costs and
 * metrics, derived predicates (stratified). Durative actions, preferences, trajectory constraints, timed
 * initial literals and object fluents are refused with an
 * {@link org.pddls.planner.UnsupportedFeatureException} naming the feature.
 */
package org.pddls.planner.validate;
