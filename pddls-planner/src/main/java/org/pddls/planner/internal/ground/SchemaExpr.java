package org.pddls.planner.internal.ground;

import org.pddls.planner.internal.task.NumericExpr.Operator;

/** A lifted numeric expression; function arguments are encoded as in {@link SchemaFormula}. */
sealed interface SchemaExpr {

  record Num(double value) implements SchemaExpr {}

  record Fun(int function, int[] args) implements SchemaExpr {}

  record Op(Operator operator, SchemaExpr left, SchemaExpr right) implements SchemaExpr {}
}
