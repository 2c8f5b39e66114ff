/**
 * The embedded planner's heuristic search over a {@link org.pddls.planner.internal.task.GroundTask};
 * {@link org.pddls.planner.internal.search.Search#run} is the entry point.
 *
 * <p>Pieces, one job each: {@code CompiledTask} flattens the task into arrays; {@code StateRegistry}
 * stores each state once as packed fact bits and numeric values with its parent for plan extraction;
 * {@code SuccessorGenerator} finds applicable actions through an index on one precondition fact per
 * action; {@code Transition} applies an action with the contract's semantics; {@code RelaxedTask} is the
 * delete relaxation, built once, over which {@code RelaxedExploration}'s evaluators compute h_add
 * ({@code AdditiveHeuristic}), h_max ({@code MaxHeuristic}) and h_FF with helpful actions
 * ({@code FfHeuristic}); {@code LazyGreedySearch} and {@code EagerSearch} are the
 * algorithms; {@code SearchSpace} holds what they share (limits, counters).
 *
 * <p>Every search prunes only states whose heuristic is infinite, which the delete relaxation proves to
 * be dead ends, and never forgets a state it has seen; so an exhausted search proves that no plan
 * exists. Ties are broken by insertion order, so the same task and settings give the same plan.
 */
package org.pddls.planner.internal.search;
