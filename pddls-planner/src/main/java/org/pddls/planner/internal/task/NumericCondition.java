package org.pddls.planner.internal.task;

import java.util.Objects;

/** {@code left op right}; false when either side is undefined. */
public record NumericCondition(Comparator comparator, NumericExpr left, NumericExpr right) {

  public enum Comparator { LESS, LESS_OR_EQUAL, EQUAL, GREATER_OR_EQUAL, GREATER }

  public NumericCondition {
    Objects.requireNonNull(comparator, "comparator");
    Objects.requireNonNull(left, "left");
    Objects.requireNonNull(right, "right");
  }

  public boolean holds(double[] values) {
    double l = left.evaluate(values);
    double r = right.evaluate(values);
    if (Double.isNaN(l) || Double.isNaN(r)) {
      return false;
    }
    return switch (comparator) {
      case LESS -> l < r;
      case LESS_OR_EQUAL -> l <= r;
      case EQUAL -> l == r;
      case GREATER_OR_EQUAL -> l >= r;
      case GREATER -> l > r;
    };
  }
}
