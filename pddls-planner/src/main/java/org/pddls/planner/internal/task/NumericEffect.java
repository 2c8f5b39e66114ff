package org.pddls.planner.internal.task;

import java.util.Objects;

/** {@code (kind variable value)}, e.g. {@code (increase (fuel t1) 3)}. */
public record NumericEffect(Kind kind, int variable, NumericExpr value) {

  public enum Kind { ASSIGN, INCREASE, DECREASE, SCALE_UP, SCALE_DOWN }

  public NumericEffect {
    Objects.requireNonNull(kind, "kind");
    Objects.requireNonNull(value, "value");
  }

  /** The variable's new value given the state before; NaN when undefined. */
  public double apply(double current, double[] before) {
    double operand = value.evaluate(before);
    return switch (kind) {
      case ASSIGN -> operand;
      case INCREASE -> current + operand;
      case DECREASE -> current - operand;
      case SCALE_UP -> current * operand;
      case SCALE_DOWN -> operand == 0 ? Double.NaN : current / operand;
    };
  }
}
