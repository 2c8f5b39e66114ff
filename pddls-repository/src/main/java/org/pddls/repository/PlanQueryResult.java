package org.pddls.repository;

import org.pddls.resolver.Resolution;

/** What a plan query gives: the resolution of the problem over the selected skills, and the selection. */
public record PlanQueryResult(Resolution resolution, SkillSelection selection) {}
