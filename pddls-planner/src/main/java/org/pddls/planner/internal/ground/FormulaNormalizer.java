package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.model.And;
import org.pddls.core.model.Arithmetic;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Comparison;
import org.pddls.core.model.Expression;
import org.pddls.core.model.Formula;
import org.pddls.core.model.FunctionTerm;
import org.pddls.core.model.Imply;
import org.pddls.core.model.IsViolated;
import org.pddls.core.model.Modal;
import org.pddls.core.model.Not;
import org.pddls.core.model.NumberLiteral;
import org.pddls.core.model.NumericExpression;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.Or;
import org.pddls.core.model.Preference;
import org.pddls.core.model.Quantified;
import org.pddls.core.model.Quantifier;
import org.pddls.core.model.SpecialValue;
import org.pddls.core.model.Term;
import org.pddls.core.model.Timed;
import org.pddls.core.model.Variable;
import org.pddls.planner.PlanningException;
import org.pddls.planner.internal.task.NumericCondition.Comparator;
import org.pddls.planner.internal.task.NumericExpr.Operator;

/** Turns model formulas into {@link SchemaFormula}s in negation normal form over a {@link Scope}. */
final class FormulaNormalizer {

  private final Universe universe;

  FormulaNormalizer(Universe universe) {
    this.universe = universe;
  }

  SchemaFormula normalize(Formula formula, Scope scope) {
    return formula == null ? SchemaFormula.TRUE : convert(formula, false, scope);
  }

  private SchemaFormula convert(Formula f, boolean negated, Scope scope) {
    if (f instanceof Atom a) {
      return new SchemaFormula.Lit(
          universe.predicate(a.predicate(), a.arguments().size()), args(a.arguments(), scope), !negated);
    } else if (f instanceof Not n) {
      return convert(n.operand(), !negated, scope);
    } else if (f instanceof And a) {
      return junction(!negated, a.operands(), negated, scope);
    } else if (f instanceof Or o) {
      return junction(negated, o.operands(), negated, scope);
    } else if (f instanceof Imply i) {
      SchemaFormula left = convert(i.antecedent(), !negated, scope);
      SchemaFormula right = convert(i.consequent(), negated, scope);
      return new SchemaFormula.Junction(negated, List.of(left, right));
    } else if (f instanceof Quantified q) {
      Map<String, Integer> hidden = new HashMap<>();
      int[] slots = scope.open(q.variables(), hidden);
      SchemaFormula body = convert(q.body(), negated, scope);
      scope.close(hidden);
      boolean universal = (q.quantifier() == Quantifier.FORALL) != negated;
      return slots.length == 0 ? body : new SchemaFormula.Quant(universal, slots, body);
    } else if (f instanceof Comparison c) {
      return comparison(c, negated, scope);
    } else if (f instanceof Preference) {
      throw Unsupported.preferences();
    } else if (f instanceof Timed) {
      throw Unsupported.durative();
    } else if (f instanceof Modal) {
      throw Unsupported.constraints();
    }
    throw new PlanningException("unexpected formula " + f.getClass().getSimpleName());
  }

  private SchemaFormula junction(boolean conjunction, List<Formula> parts, boolean negated, Scope scope) {
    List<SchemaFormula> out = new ArrayList<>(parts.size());
    for (Formula part : parts) {
      out.add(convert(part, negated, scope));
    }
    return out.size() == 1 ? out.get(0) : new SchemaFormula.Junction(conjunction, out);
  }

  private SchemaFormula comparison(Comparison c, boolean negated, Scope scope) {
    if (isObjectTerm(c.left()) && isObjectTerm(c.right())) {
      if (!c.operator().equals("=")) {
        throw new PlanningException("'" + c.operator() + "' compares objects; only '=' does");
      }
      return new SchemaFormula.Eq(arg((Term) c.left(), scope), arg((Term) c.right(), scope), !negated);
    }
    SchemaExpr left = expr(c.left(), scope);
    SchemaExpr right = expr(c.right(), scope);
    Comparator op = switch (c.operator()) {
      case "<" -> negated ? Comparator.GREATER_OR_EQUAL : Comparator.LESS;
      case "<=" -> negated ? Comparator.GREATER : Comparator.LESS_OR_EQUAL;
      case ">" -> negated ? Comparator.LESS_OR_EQUAL : Comparator.GREATER;
      case ">=" -> negated ? Comparator.LESS : Comparator.GREATER_OR_EQUAL;
      case "=" -> negated ? null : Comparator.EQUAL;
      default -> throw new PlanningException("unknown comparison '" + c.operator() + "'");
    };
    if (op == null) {
      return new SchemaFormula.Junction(false, List.of(
          new SchemaFormula.NumCmp(Comparator.LESS, left, right),
          new SchemaFormula.NumCmp(Comparator.GREATER, left, right)));
    }
    return new SchemaFormula.NumCmp(op, left, right);
  }

  private static boolean isObjectTerm(Expression e) {
    return e instanceof Variable || e instanceof ObjectName;
  }

  SchemaExpr expr(Expression e, Scope scope) {
    if (e instanceof NumberLiteral n) {
      return new SchemaExpr.Num(n.value().doubleValue());
    } else if (e instanceof FunctionTerm t) {
      return fun(t, scope);
    } else if (e instanceof Arithmetic a) {
      List<NumericExpression> ops = a.operands();
      Operator op = switch (a.operator()) {
        case "+" -> Operator.ADD;
        case "-" -> Operator.SUBTRACT;
        case "*" -> Operator.MULTIPLY;
        case "/" -> Operator.DIVIDE;
        default -> throw new PlanningException("unknown arithmetic operator '" + a.operator() + "'");
      };
      if (ops.isEmpty()) {
        throw new PlanningException("'" + a.operator() + "' without operands");
      }
      if (ops.size() == 1) {
        SchemaExpr only = expr(ops.get(0), scope);
        return op == Operator.SUBTRACT ? new SchemaExpr.Op(op, new SchemaExpr.Num(0), only) : only;
      }
      SchemaExpr result = expr(ops.get(0), scope);
      for (int i = 1; i < ops.size(); i++) {
        result = new SchemaExpr.Op(op, result, expr(ops.get(i), scope));
      }
      return result;
    } else if (e instanceof SpecialValue s) {
      if (s.kind() == SpecialValue.Kind.UNDEFINED) {
        return new SchemaExpr.Num(Double.NaN);
      }
      throw Unsupported.durative();
    } else if (e instanceof IsViolated) {
      throw Unsupported.preferences();
    } else if (e instanceof Variable || e instanceof ObjectName) {
      throw new PlanningException("object '" + e + "' used where a number is expected");
    }
    throw new PlanningException("unexpected expression " + e.getClass().getSimpleName());
  }

  SchemaExpr.Fun fun(FunctionTerm t, Scope scope) {
    return new SchemaExpr.Fun(universe.function(t.function()), args(t.arguments(), scope));
  }

  int[] args(List<Term> terms, Scope scope) {
    int[] out = new int[terms.size()];
    for (int i = 0; i < out.length; i++) {
      out[i] = arg(terms.get(i), scope);
    }
    return out;
  }

  private int arg(Term t, Scope scope) {
    if (t instanceof Variable v) {
      return SchemaFormula.slotArg(scope.slot(v.name()));
    } else if (t instanceof ObjectName o) {
      return universe.object(o.name());
    }
    throw Unsupported.objectFluents();
  }
}
