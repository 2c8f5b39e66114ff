package org.pddls.planner.validate.internal;

import java.math.BigDecimal;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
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
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.Or;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.Quantified;
import org.pddls.core.model.SpecialValue;
import org.pddls.core.model.Term;
import org.pddls.core.model.TypedName;
import org.pddls.core.model.Variable;

/**
 * Writes a formula or expression as PDDL text with the bound variables replaced by their objects, so a
 * report names the literal that is false in the plan's terms: {@code (clear c)}, not {@code (clear ?to)}.
 * Variables a quantifier binds inside the formula stay variables.
 */
final class FormulaText {
  private final Model model;
  private final Bindings bindings;
  private final Set<String> shadowed = new HashSet<>();

  private FormulaText(Model model, Bindings bindings) {
    this.model = model;
    this.bindings = bindings;
  }

  static String of(Formula formula, Model model, Bindings bindings) {
    StringBuilder out = new StringBuilder();
    new FormulaText(model, bindings).formula(formula, out);
    return out.toString();
  }

  static String of(Expression expression, Model model, Bindings bindings) {
    StringBuilder out = new StringBuilder();
    new FormulaText(model, bindings).expression(expression, out);
    return out.toString();
  }

  private void formula(Formula formula, StringBuilder out) {
    if (formula instanceof Atom atom) {
      application(atom.predicate(), atom.arguments(), out);
    } else if (formula instanceof Not not) {
      out.append("(not ");
      formula(not.operand(), out);
      out.append(')');
    } else if (formula instanceof And and) {
      list("and", and.operands(), out);
    } else if (formula instanceof Or or) {
      list("or", or.operands(), out);
    } else if (formula instanceof Imply imply) {
      list("imply", List.of(imply.antecedent(), imply.consequent()), out);
    } else if (formula instanceof Quantified quantified) {
      quantified(quantified, out);
    } else if (formula instanceof Comparison comparison) {
      out.append('(').append(comparison.operator()).append(' ');
      expression(comparison.left(), out);
      out.append(' ');
      expression(comparison.right(), out);
      out.append(')');
    } else {
      out.append("(").append(formula.getClass().getSimpleName().toLowerCase()).append(" ...)");
    }
  }

  private void list(String keyword, List<Formula> operands, StringBuilder out) {
    out.append('(').append(keyword);
    for (Formula operand : operands) {
      out.append(' ');
      formula(operand, out);
    }
    out.append(')');
  }

  private void quantified(Quantified quantified, StringBuilder out) {
    out.append('(').append(quantified.quantifier().keyword()).append(" (");
    Set<String> added = new HashSet<>();
    for (int i = 0; i < quantified.variables().size(); i++) {
      TypedName variable = quantified.variables().get(i);
      out.append(i == 0 ? "" : " ").append(variable.name());
      if (variable.type() != null) {
        List<String> names = variable.type().names();
        out.append(" - ").append(names.size() == 1 ? names.get(0) : "(either " + String.join(" ", names) + ")");
      }
      if (shadowed.add(PddlNames.key(variable.name()))) {
        added.add(PddlNames.key(variable.name()));
      }
    }
    out.append(") ");
    formula(quantified.body(), out);
    out.append(')');
    shadowed.removeAll(added);
  }

  private void application(String name, List<Term> arguments, StringBuilder out) {
    out.append('(').append(name);
    for (Term argument : arguments) {
      out.append(' ');
      term(argument, out);
    }
    out.append(')');
  }

  private void term(Term term, StringBuilder out) {
    if (term instanceof Variable variable) {
      int bound = shadowed.contains(PddlNames.key(variable.name())) ? -1 : bindings.get(variable.name());
      out.append(bound < 0 ? variable.name() : model.objectName(bound));
    } else if (term instanceof ObjectName name) {
      int id = model.objects.find(name.name());
      out.append(id < 0 ? name.name() : model.objectName(id));
    } else {
      expression((FunctionTerm) term, out);
    }
  }

  private void expression(Expression expression, StringBuilder out) {
    if (expression instanceof FunctionTerm function) {
      application(function.function(), function.arguments(), out);
    } else if (expression instanceof Term term) {
      term(term, out);
    } else if (expression instanceof NumberLiteral number) {
      out.append(plain(number.value()));
    } else if (expression instanceof Arithmetic arithmetic) {
      out.append('(').append(arithmetic.operator());
      for (Expression operand : arithmetic.operands()) {
        out.append(' ');
        expression(operand, out);
      }
      out.append(')');
    } else if (expression instanceof SpecialValue special) {
      out.append(special.kind().keyword());
    } else {
      out.append(expression);
    }
  }

  static String plain(BigDecimal value) {
    return value.stripTrailingZeros().scale() <= 0
        ? value.setScale(0, java.math.RoundingMode.UNNECESSARY).toPlainString()
        : value.toPlainString();
  }

  static String number(double value) {
    return org.pddls.core.plan.PlanText.formatNumber(value);
  }
}
