package org.pddls.planner.internal.ground;

import java.util.List;
import org.pddls.planner.internal.task.NumericCondition;

/** A ground formula in NNF over atom-table ids, simplified as it is built (no constants inside junctions). */
sealed interface GroundFormula {

  record Lit(int atom, boolean positive) implements GroundFormula {}

  record Junction(boolean conjunction, List<GroundFormula> parts) implements GroundFormula {}

  record Num(NumericCondition condition) implements GroundFormula {}

  record Const(boolean value) implements GroundFormula {}

  Const TRUE = new Const(true);
  Const FALSE = new Const(false);
}
