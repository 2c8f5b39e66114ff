package org.pddls.planner.internal.ground;

import java.util.List;
import org.pddls.planner.internal.task.NumericEffect;
import org.pddls.planner.internal.task.NumericExpr;

/**
 * A ground action before the ground exploration and the final numbering: facts are atom-table ids,
 * numeric variables {@link NumericTable} ids. An {@code axiom} is a rule of a derived predicate in the
 * same shape (its body the precondition, its head the one add): the exploration reaches its head as an
 * action's add, and the assembler turns it into a {@link org.pddls.planner.internal.task.GroundAxiom}.
 */
record ProtoAction(String name, List<String> arguments, Clause precondition, List<Effect> effects,
    NumericExpr cost, boolean auxiliary, boolean axiom) {

  ProtoAction(String name, List<String> arguments, Clause precondition, List<Effect> effects,
      NumericExpr cost, boolean auxiliary) {
    this(name, arguments, precondition, effects, cost, auxiliary, false);
  }

  record Effect(Clause condition, int[] add, int[] delete, List<NumericEffect> numeric) {}
}
