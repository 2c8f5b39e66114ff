package org.pddls.planner.internal.ground;

import java.math.BigDecimal;
import org.pddls.planner.internal.task.NumericCondition.Comparator;

/** Prints lifted formulas under a binding as PDDL, with the declared spelling of every name. */
final class FormulaText {

  private final Universe universe;
  private final String[] slotNames;

  FormulaText(Universe universe, String[] slotNames) {
    this.universe = universe;
    this.slotNames = slotNames;
  }

  String print(SchemaFormula f, int[] binding) {
    StringBuilder b = new StringBuilder();
    print(f, binding, b);
    return b.toString();
  }

  private void print(SchemaFormula f, int[] binding, StringBuilder b) {
    if (f instanceof SchemaFormula.Lit l) {
      if (!l.positive()) {
        b.append("(not ");
      }
      b.append('(').append(universe.predicateName(l.predicate()));
      args(l.args(), binding, b);
      b.append(')');
      if (!l.positive()) {
        b.append(')');
      }
    } else if (f instanceof SchemaFormula.Eq e) {
      b.append(e.positive() ? "(= " : "(not (= ");
      arg(e.left(), binding, b);
      b.append(' ');
      arg(e.right(), binding, b);
      b.append(e.positive() ? ")" : "))");
    } else if (f instanceof SchemaFormula.Junction j) {
      b.append(j.conjunction() ? "(and" : "(or");
      for (SchemaFormula part : j.parts()) {
        b.append(' ');
        print(part, binding, b);
      }
      b.append(')');
    } else if (f instanceof SchemaFormula.Quant q) {
      b.append(q.universal() ? "(forall (" : "(exists (");
      for (int i = 0; i < q.slots().length; i++) {
        b.append(i == 0 ? "" : " ").append(slotNames[q.slots()[i]]);
      }
      b.append(") ");
      print(q.body(), binding, b);
      b.append(')');
    } else if (f instanceof SchemaFormula.NumCmp c) {
      b.append('(').append(symbol(c.comparator())).append(' ');
      expr(c.left(), binding, b);
      b.append(' ');
      expr(c.right(), binding, b);
      b.append(')');
    } else {
      b.append(((SchemaFormula.Const) f).value() ? "(and)" : "(or)");
    }
  }

  private void expr(SchemaExpr e, int[] binding, StringBuilder b) {
    if (e instanceof SchemaExpr.Num n) {
      b.append(Double.isNaN(n.value()) ? "undefined" : BigDecimal.valueOf(n.value()).stripTrailingZeros().toPlainString());
    } else if (e instanceof SchemaExpr.Fun f) {
      b.append('(').append(universe.functionName(f.function()));
      args(f.args(), binding, b);
      b.append(')');
    } else {
      SchemaExpr.Op o = (SchemaExpr.Op) e;
      b.append('(').append(switch (o.operator()) {
        case ADD -> "+";
        case SUBTRACT -> "-";
        case MULTIPLY -> "*";
        case DIVIDE -> "/";
      }).append(' ');
      expr(o.left(), binding, b);
      b.append(' ');
      expr(o.right(), binding, b);
      b.append(')');
    }
  }

  private void args(int[] args, int[] binding, StringBuilder b) {
    for (int a : args) {
      b.append(' ');
      arg(a, binding, b);
    }
  }

  private void arg(int a, int[] binding, StringBuilder b) {
    int v = Matcher.value(a, binding);
    b.append(v >= 0 ? universe.objectName(v) : slotNames[SchemaFormula.slotOf(a)]);
  }

  static String symbol(Comparator c) {
    return switch (c) {
      case LESS -> "<";
      case LESS_OR_EQUAL -> "<=";
      case EQUAL -> "=";
      case GREATER_OR_EQUAL -> ">=";
      case GREATER -> ">";
    };
  }
}
