package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.List;
import org.pddls.planner.internal.task.Condition;
import org.pddls.planner.internal.task.ConditionalEffect;
import org.pddls.planner.internal.task.GroundAction;
import org.pddls.planner.internal.task.GroundTask;
import org.pddls.planner.internal.task.NumericCondition;
import org.pddls.planner.internal.task.NumericEffect;
import org.pddls.planner.internal.task.NumericExpr;

/** Ground tasks as short readable text, so tests compare with what a reader expects. */
final class TaskText {

  private TaskText() {}

  /** e.g. {@code "move a b: (at a) !(busy) -> -(at a) +(at b)"}; effects with conditions in brackets. */
  static String action(GroundTask t, GroundAction a) {
    StringBuilder b = new StringBuilder(a.auxiliary() ? "*" : "").append(a.name());
    a.arguments().forEach(x -> b.append(' ').append(x));
    b.append(":").append(condition(t, a.precondition())).append(" ->");
    for (ConditionalEffect e : a.effects()) {
      boolean conditional = !e.condition().isTrue();
      if (conditional) {
        b.append(" [when").append(condition(t, e.condition())).append(":");
      }
      for (int f : e.delete()) {
        b.append(" -").append(t.facts().get(f));
      }
      for (int f : e.add()) {
        b.append(" +").append(t.facts().get(f));
      }
      for (NumericEffect n : e.numeric()) {
        b.append(' ').append(n.kind().name().toLowerCase()).append(' ')
            .append(t.numericVariables().get(n.variable())).append(' ').append(expr(t, n.value()));
      }
      if (conditional) {
        b.append(']');
      }
    }
    if (!(a.cost() instanceof NumericExpr.Constant c && c.value() == 1)) {
      b.append(" cost ").append(expr(t, a.cost()));
    }
    return b.toString();
  }

  static List<String> actions(GroundTask t) {
    List<String> out = new ArrayList<>();
    t.actions().forEach(a -> out.add(action(t, a)));
    return out;
  }

  static String condition(GroundTask t, Condition c) {
    StringBuilder b = new StringBuilder();
    for (int f : c.positive()) {
      b.append(' ').append(t.facts().get(f));
    }
    for (int f : c.negative()) {
      b.append(" !").append(t.facts().get(f));
    }
    for (NumericCondition n : c.numeric()) {
      b.append(" (").append(FormulaText.symbol(n.comparator())).append(' ').append(expr(t, n.left()))
          .append(' ').append(expr(t, n.right())).append(')');
    }
    return b.toString();
  }

  static String expr(GroundTask t, NumericExpr e) {
    if (e instanceof NumericExpr.Constant c) {
      return c.value() == Math.rint(c.value()) ? String.valueOf((long) c.value()) : String.valueOf(c.value());
    } else if (e instanceof NumericExpr.Variable v) {
      return t.numericVariables().get(v.id());
    }
    NumericExpr.Binary b = (NumericExpr.Binary) e;
    String op = switch (b.operator()) {
      case ADD -> "+";
      case SUBTRACT -> "-";
      case MULTIPLY -> "*";
      case DIVIDE -> "/";
    };
    return "(" + op + " " + expr(t, b.left()) + " " + expr(t, b.right()) + ")";
  }

  static List<String> initialFacts(GroundTask t) {
    List<String> out = new ArrayList<>();
    t.initialFacts().stream().forEach(i -> out.add(t.facts().get(i)));
    return out;
  }
}
