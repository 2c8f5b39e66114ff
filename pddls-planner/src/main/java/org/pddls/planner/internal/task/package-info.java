/**
 * The ground task: what the grounder produces from a PDDL domain and problem and what the search reads.
 *
 * <p>Everything is indexed by int so that states are bit sets plus a double array: facts (ground
 * atoms) and numeric variables (ground function terms) have ids, and every condition is a
 * conjunction (disjunctions are split into copies of an action by the grounder). Semantics follow PDDL
 * 2.1: all conditions of an action — its precondition and every effect's condition — are evaluated in
 * the state before the action; deletes are applied before adds (so an atom both deleted and added
 * holds afterwards); numeric effects are simultaneous, their right-hand sides evaluated in the state
 * before. A numeric variable whose value is undefined holds {@link Double#NaN}; an action whose
 * precondition, effect or cost reads an undefined variable is not applicable. Derived facts (the heads
 * of {@link org.pddls.planner.internal.task.GroundAxiom}s) are part of every state the search sees, but
 * a function of its other facts and values: recomputed after every action, never set by one.
 */
package org.pddls.planner.internal.task;
