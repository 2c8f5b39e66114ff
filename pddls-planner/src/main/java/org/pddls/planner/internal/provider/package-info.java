/**
 * The built-in {@link org.pddls.planner.PlannerProvider}s, which {@link org.pddls.planner.PlannerRegistry}
 * lists: one per planner, each turning a {@link org.pddls.planner.PlannerRequest} into that planner's
 * own settings.
 */
package org.pddls.planner.internal.provider;
