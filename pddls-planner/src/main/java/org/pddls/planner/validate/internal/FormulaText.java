package org.pddls.planner.validate.internal;

import java.util.function.UnaryOperator;
import org.pddls.core.model.Expression;
import org.pddls.core.model.Formula;
import org.pddls.core.write.PddlWriter;

/**
 * Writes a formula or expression as PDDL text with the bound variables replaced by their objects, so a
 * report names the literal that is false in the plan's terms: {@code (clear c)}, not {@code (clear ?to)}.
 * Variables a quantifier binds inside the formula stay variables; objects are spelled as declared.
 */
final class FormulaText {

  private FormulaText() {}

  static String of(Formula formula, Model model, Bindings bindings) {
    return PddlWriter.formula(formula, variables(model, bindings), objects(model));
  }

  static String of(Expression expression, Model model, Bindings bindings) {
    return PddlWriter.expression(expression, variables(model, bindings), objects(model));
  }

  static String number(double value) {
    return org.pddls.core.plan.PlanText.formatNumber(value);
  }

  private static UnaryOperator<String> variables(Model model, Bindings bindings) {
    return name -> {
      int bound = bindings.get(name);
      return bound < 0 ? name : model.objectName(bound);
    };
  }

  private static UnaryOperator<String> objects(Model model) {
    return name -> {
      int id = model.objects.find(name);
      return id < 0 ? name : model.objectName(id);
    };
  }
}
