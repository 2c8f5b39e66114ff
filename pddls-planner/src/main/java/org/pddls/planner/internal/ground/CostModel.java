package org.pddls.planner.internal.ground;

import java.util.List;
import org.pddls.core.model.FunctionTerm;
import org.pddls.core.model.Metric;
import org.pddls.core.model.Optimization;
import org.pddls.core.model.PddlNames;
import org.pddls.planner.internal.task.NumericEffect.Kind;

/**
 * How {@code total-cost} is treated. COST: the metric minimizes it and actions only increase it
 * unconditionally and nothing reads it, so each increase becomes the action's cost (as in
 * {@code :action-costs}). IGNORED: no metric; as Fast Downward does, the task has unit cost and the
 * increases are dropped. VARIABLE: anything else (another metric, conditional increases, reading it):
 * total-cost stays an ordinary numeric variable and the task has unit cost, so the search does not
 * optimize that metric.
 */
enum CostModel {
  COST, IGNORED, VARIABLE;

  static CostModel of(Metric metric, int totalCost, List<ActionSchema> schemas, SchemaFormula goal) {
    if (totalCost < 0) {
      return VARIABLE;
    }
    boolean readOrUnusual = Reads.function(goal, totalCost);
    for (ActionSchema schema : schemas) {
      for (SchemaFormula f : schema.precondition()) {
        readOrUnusual |= Reads.function(f, totalCost);
      }
      for (EffectSchema e : schema.effects()) {
        boolean unconditional = e.forallSlots().length == 0
            && e.condition() instanceof SchemaFormula.Const c && c.value();
        readOrUnusual |= Reads.function(e.condition(), totalCost);
        for (EffectSchema.Update u : e.updates()) {
          readOrUnusual |= Reads.function(u.value(), totalCost);
          if (u.target().function() == totalCost && (u.kind() != Kind.INCREASE || !unconditional)) {
            readOrUnusual = true;
          }
        }
      }
    }
    if (readOrUnusual) {
      return VARIABLE;
    }
    if (metric == null) {
      return IGNORED;
    }
    boolean minimizesTotalCost = metric.optimization() == Optimization.MINIMIZE
        && metric.expression() instanceof FunctionTerm t && t.arguments().isEmpty()
        && PddlNames.same(t.function(), "total-cost");
    return minimizesTotalCost ? COST : VARIABLE;
  }

  /** Whether formulas and expressions read a function. */
  static final class Reads {
    private Reads() {}

    static boolean function(SchemaFormula f, int function) {
      if (f instanceof SchemaFormula.Junction j) {
        return j.parts().stream().anyMatch(p -> function(p, function));
      } else if (f instanceof SchemaFormula.Quant q) {
        return function(q.body(), function);
      } else if (f instanceof SchemaFormula.NumCmp c) {
        return function(c.left(), function) || function(c.right(), function);
      }
      return false;
    }

    static boolean function(SchemaExpr e, int function) {
      if (e instanceof SchemaExpr.Fun f) {
        return f.function() == function;
      } else if (e instanceof SchemaExpr.Op o) {
        return function(o.left(), function) || function(o.right(), function);
      }
      return false;
    }
  }
}
