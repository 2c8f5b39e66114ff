package org.pddls.planner.validate.internal;

import java.util.List;
import org.pddls.core.model.And;
import org.pddls.core.model.Arithmetic;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Comparison;
import org.pddls.core.model.Expression;
import org.pddls.core.model.Formula;
import org.pddls.core.model.FunctionTerm;
import org.pddls.core.model.Imply;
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
import org.pddls.core.model.Variable;
import org.pddls.planner.PlanningException;
import org.pddls.planner.UnsupportedFeatureException;
import org.pddls.planner.validate.FailureKind;

/**
 * Truth of formulas and values of numeric expressions in one state, on the lifted model: variables are
 * bound as evaluation goes, quantifiers range over the objects of their types (or, with a guard atom,
 * over the facts of the guard's predicate; see {@link Quantification}).
 */
final class Evaluator {
  /** Numeric comparisons forgive this relative error, so that 0.1 + 0.2 = 0.3 holds as written. */
  private static final double TOLERANCE = 1e-9;

  private final Model model;
  private final State state;
  private final Quantification quantification;
  private int steps;

  Evaluator(Model model, State state) {
    this.model = model;
    this.state = state;
    this.quantification = new Quantification(model, state, this);
  }

  Model model() {
    return model;
  }

  /** The number of steps applied so far: the value of {@code total-time} in a sequential plan. */
  void steps(int value) {
    this.steps = value;
  }

  Quantification quantification() {
    return quantification;
  }

  boolean holds(Formula formula, Bindings bindings) {
    if (formula == null) {
      return true;
    }
    if (formula instanceof Atom atom) {
      return state.holds(model.predicates.intern(atom.predicate()), ground(atom.arguments(), bindings));
    }
    if (formula instanceof Not not) {
      return !holds(not.operand(), bindings);
    }
    if (formula instanceof And and) {
      for (Formula operand : and.operands()) {
        if (!holds(operand, bindings)) {
          return false;
        }
      }
      return true;
    }
    if (formula instanceof Or or) {
      for (Formula operand : or.operands()) {
        if (holds(operand, bindings)) {
          return true;
        }
      }
      return false;
    }
    if (formula instanceof Imply imply) {
      return !holds(imply.antecedent(), bindings) || holds(imply.consequent(), bindings);
    }
    if (formula instanceof Quantified quantified) {
      return quantified.quantifier() == Quantifier.EXISTS
          ? quantification.exists(quantified, bindings)
          : quantification.forall(quantified, bindings);
    }
    if (formula instanceof Comparison comparison) {
      return compare(comparison, bindings);
    }
    if (formula instanceof Preference) {
      throw new UnsupportedFeatureException(":preferences", "the plan validator does not evaluate preferences");
    }
    throw new UnsupportedFeatureException(":durative-actions",
        "the plan validator does not evaluate temporal or modal formulas such as " + formula);
  }

  private boolean compare(Comparison comparison, Bindings bindings) {
    if (isObject(comparison.left()) && isObject(comparison.right())) {
      if (!comparison.operator().equals("=")) {
        throw new PlanningException("'" + comparison.operator() + "' compares numbers, not objects: "
            + FormulaText.of(comparison, model, bindings));
      }
      return term((Term) comparison.left(), bindings) == term((Term) comparison.right(), bindings);
    }
    double left = value(numeric(comparison.left(), comparison, bindings), bindings);
    double right = value(numeric(comparison.right(), comparison, bindings), bindings);
    double slack = TOLERANCE * Math.max(1.0, Math.max(Math.abs(left), Math.abs(right)));
    return switch (comparison.operator()) {
      case "=" -> Math.abs(left - right) <= slack;
      case "<" -> left < right - slack;
      case "<=" -> left <= right + slack;
      case ">" -> left > right + slack;
      case ">=" -> left >= right - slack;
      default -> throw new PlanningException("unknown comparison '" + comparison.operator() + "'");
    };
  }

  private static boolean isObject(Expression expression) {
    return expression instanceof Variable || expression instanceof ObjectName;
  }

  private NumericExpression numeric(Expression expression, Comparison in, Bindings bindings) {
    if (expression instanceof NumericExpression numeric) {
      return numeric;
    }
    throw new PlanningException("an object is compared with a number in " + FormulaText.of(in, model, bindings));
  }

  double value(NumericExpression expression, Bindings bindings) {
    if (expression instanceof NumberLiteral number) {
      return number.value().doubleValue();
    }
    if (expression instanceof FunctionTerm function) {
      Double value = state.value(fluent(function, bindings));
      if (value == null) {
        String text = FormulaText.of(function, model, bindings);
        throw new EvaluationException(FailureKind.UNDEFINED_VALUE, List.of(), text + " has no value");
      }
      return value;
    }
    if (expression instanceof Arithmetic arithmetic) {
      return arithmetic(arithmetic, bindings);
    }
    if (expression instanceof SpecialValue special && special.kind() == SpecialValue.Kind.TOTAL_TIME) {
      return steps;
    }
    if (expression instanceof SpecialValue special) {
      throw new UnsupportedFeatureException(":durative-actions",
          "the plan validator does not evaluate '" + special.kind().keyword() + "'");
    }
    throw new UnsupportedFeatureException(":preferences", "the plan validator does not evaluate " + expression);
  }

  private double arithmetic(Arithmetic arithmetic, Bindings bindings) {
    List<NumericExpression> operands = arithmetic.operands();
    double result = value(operands.get(0), bindings);
    if (operands.size() == 1) {
      return arithmetic.operator().equals("-") ? -result : result;
    }
    for (NumericExpression operand : operands.subList(1, operands.size())) {
      double next = value(operand, bindings);
      switch (arithmetic.operator()) {
        case "+" -> result += next;
        case "-" -> result -= next;
        case "*" -> result *= next;
        case "/" -> {
          if (next == 0) {
            throw new EvaluationException(FailureKind.ARITHMETIC_ERROR, List.of(),
                "division by zero in " + FormulaText.of(arithmetic, model, bindings));
          }
          result /= next;
        }
        default -> throw new PlanningException("unknown arithmetic operator '" + arithmetic.operator() + "'");
      }
    }
    return result;
  }

  State.FluentKey fluent(FunctionTerm function, Bindings bindings) {
    return new State.FluentKey(model.functions.intern(function.function()), ground(function.arguments(), bindings));
  }

  Tuple ground(List<Term> arguments, Bindings bindings) {
    if (arguments.isEmpty()) {
      return Tuple.EMPTY;
    }
    int[] ids = new int[arguments.size()];
    for (int i = 0; i < ids.length; i++) {
      ids[i] = term(arguments.get(i), bindings);
    }
    return new Tuple(ids);
  }

  int term(Term term, Bindings bindings) {
    if (term instanceof Variable variable) {
      int value = bindings.get(variable.name());
      if (value < 0) {
        throw new PlanningException("free variable " + variable.name() + ": the domain is not well formed");
      }
      return value;
    }
    if (term instanceof ObjectName name) {
      return model.objects.intern(name.name());
    }
    throw new UnsupportedFeatureException(":object-fluents",
        "the plan validator does not evaluate object fluents such as " + FormulaText.of(term, model, bindings));
  }

  /**
   * The parts of a false formula that make it false, as ground PDDL text: the false conjuncts of a
   * conjunction (recursively), the atom or negated atom itself, or the whole disjunction, quantifier or
   * comparison. {@code values} receives the values of the fluents a false comparison reads.
   */
  void explainFalse(Formula formula, Bindings bindings, List<String> literals, List<String> values) {
    if (formula instanceof And and) {
      for (Formula operand : and.operands()) {
        if (!holds(operand, bindings)) {
          explainFalse(operand, bindings, literals, values);
        }
      }
      return;
    }
    literals.add(FormulaText.of(formula, model, bindings));
    if (formula instanceof Comparison comparison) {
      fluentValues(comparison.left(), bindings, values);
      fluentValues(comparison.right(), bindings, values);
    }
  }

  private void fluentValues(Expression expression, Bindings bindings, List<String> out) {
    if (expression instanceof FunctionTerm function && model.declaresFunction(function.function())) {
      Double value = state.value(fluent(function, bindings));
      out.add(FormulaText.of(function, model, bindings) + " = "
          + (value == null ? "undefined" : FormulaText.number(value)));
    } else if (expression instanceof Arithmetic arithmetic) {
      arithmetic.operands().forEach(operand -> fluentValues(operand, bindings, out));
    }
  }
}
