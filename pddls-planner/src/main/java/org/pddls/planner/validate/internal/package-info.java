/** The lifted plan validator behind {@link org.pddls.planner.validate.PlanValidator}; not an API. */
package org.pddls.planner.validate.internal;
