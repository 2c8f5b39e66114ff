/**
 * The PDDLS resolver of the paper's figure "Input and output of PDDLS Resolver and PDDL Solver": PDDLS
 * domain(s) + PDDLS problem + knowledge → plain PDDL that any planner reads, plus a report of what was added
 * and why. Built once ({@link org.pddls.resolver.Resolver#builder()}: knowledge loaded, TBox classified),
 * it resolves many problems, as a robot's control loop re-resolves while the scene changes.
 */
package org.pddls.resolver;
