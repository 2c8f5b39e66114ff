package org.pddls.planner.internal.ground;

import java.util.List;
import org.pddls.planner.internal.task.NumericEffect;
import org.pddls.planner.internal.task.NumericExpr;

/**
 * A ground action before the ground exploration and the final numbering: facts are atom-table ids,
 * numeric variables {@link NumericTable} ids.
 */
record ProtoAction(String name, List<String> arguments, Clause precondition, List<Effect> effects,
    NumericExpr cost, boolean auxiliary) {

  record Effect(Clause condition, int[] add, int[] delete, List<NumericEffect> numeric) {}
}
