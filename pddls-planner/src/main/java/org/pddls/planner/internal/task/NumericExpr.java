package org.pddls.planner.internal.task;

/** A ground numeric expression over numeric variable ids. */
public sealed interface NumericExpr {

  /** The value in a state's numeric variables, NaN if any variable read is undefined. */
  double evaluate(double[] values);

  record Constant(double value) implements NumericExpr {
    @Override
    public double evaluate(double[] values) {
      return value;
    }
  }

  record Variable(int id) implements NumericExpr {
    @Override
    public double evaluate(double[] values) {
      return values[id];
    }
  }

  enum Operator { ADD, SUBTRACT, MULTIPLY, DIVIDE }

  /** Division by zero is undefined (NaN), as VAL treats it. */
  record Binary(Operator operator, NumericExpr left, NumericExpr right) implements NumericExpr {
    @Override
    public double evaluate(double[] values) {
      double l = left.evaluate(values);
      double r = right.evaluate(values);
      return switch (operator) {
        case ADD -> l + r;
        case SUBTRACT -> l - r;
        case MULTIPLY -> l * r;
        case DIVIDE -> r == 0 ? Double.NaN : l / r;
      };
    }
  }
}
