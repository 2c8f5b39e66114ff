package org.pddls.planner.internal.ground;

import java.util.List;
import org.pddls.planner.internal.task.NumericCondition.Comparator;

/**
 * A lifted formula in negation normal form: negation sits only on atoms and equalities, {@code imply} is
 * gone. An argument {@code a >= 0} is an object id, {@code a < 0} the variable slot {@code -1 - a}.
 */
sealed interface SchemaFormula {

  static int slotArg(int slot) {
    return -1 - slot;
  }

  static boolean isSlot(int arg) {
    return arg < 0;
  }

  static int slotOf(int arg) {
    return -1 - arg;
  }

  /** {@code (p args)} or its negation. */
  record Lit(int predicate, int[] args, boolean positive) implements SchemaFormula {}

  /** {@code (= a b)} over objects, or its negation. */
  record Eq(int left, int right, boolean positive) implements SchemaFormula {}

  record Junction(boolean conjunction, List<SchemaFormula> parts) implements SchemaFormula {
    public Junction {
      parts = List.copyOf(parts);
    }
  }

  /** Quantified over fresh slots; each slot's objects are in the schema's slot types. */
  record Quant(boolean universal, int[] slots, SchemaFormula body) implements SchemaFormula {}

  record NumCmp(Comparator comparator, SchemaExpr left, SchemaExpr right) implements SchemaFormula {}

  record Const(boolean value) implements SchemaFormula {}

  Const TRUE = new Const(true);
  Const FALSE = new Const(false);
}
