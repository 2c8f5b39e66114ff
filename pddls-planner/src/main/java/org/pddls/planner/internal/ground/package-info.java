/**
 * The grounder: {@link org.pddls.planner.internal.ground.Grounder#ground} turns a PDDL domain and problem
 * into the {@link org.pddls.planner.internal.task.GroundTask} the search reads.
 *
 * <p>Stages, one class each: {@code FeatureGuard} refuses what is not planned here (durative actions,
 * preferences, timed initial literals, trajectory constraints, object fluents, derived predicates that
 * are not stratified) with an {@link org.pddls.planner.UnsupportedFeatureException}; {@code
 * ActionNormalizer} and {@code FormulaNormalizer} put conditions in negation normal form, lift top-level
 * existentials to hidden parameters and flatten effects, and read each rule of a derived predicate as an
 * action whose one add is its head (the assembler turns those into the task's axioms); {@code LiftedReachability} computes relaxed reachability on the lifted
 * task as a Datalog program (joins over reached atoms in {@code Matcher}, never a parameter cross
 * product; disjunctions are split per rule so that their atoms bind parameters); {@code
 * ActionInstantiator} grounds every reached binding (static atoms and functions folded, quantifiers
 * expanded, preconditions split into DNF copies, or compiled by {@code DisjunctionCompiler} when the DNF
 * would blow up); {@code GroundExploration} redoes relaxed reachability exactly on the ground actions;
 * {@code TaskAssembler} numbers what is reachable in a fixed order and compiles a non-conjunctive goal;
 * {@code GoalAnalysis} names the goal literals proven unreachable.
 *
 * <p>Costs ({@code CostModel}): under {@code (:metric minimize (total-cost))}, with total-cost only
 * increased unconditionally and never read, each increase becomes the action's cost and total-cost is no
 * variable. Without a metric the task has unit cost and total-cost is dropped (as in Fast Downward). With
 * any other metric total-cost stays an ordinary numeric variable and the task has unit cost: the search
 * does not optimize such metrics.
 *
 * <p>Numeric conditions are optimistic in reachability: one counts as reachable once it holds initially
 * or once a reachable effect changes a variable it reads. Variables that no reachable action changes
 * are folded to their initial values (undefined: NaN, so conditions on them are false).
 */
package org.pddls.planner.internal.ground;
