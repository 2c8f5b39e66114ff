package org.pddls.planner.validate;

import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.pddls.core.plan.PlanStep;

/**
 * The first thing that makes a plan invalid.
 *
 * @param kind what went wrong
 * @param stepNumber the 1-based number of the failing step, or 0 when the failure is the goal's
 * @param step the failing step, empty for {@link FailureKind#GOAL_NOT_SATISFIED}
 * @param falseLiterals the ground literals or conditions that are false, as PDDL text, e.g.
 *     {@code (clear c)}, {@code (not (on a b))}, {@code (>= (fuel t1) 5)}; empty when the failure is
 *     not about truth (an unknown action, a wrong type)
 * @param detail one sentence on the rest: the wrong argument, the undefined fluent, the values compared
 */
public record ValidationFailure(
    FailureKind kind, int stepNumber, Optional<PlanStep> step, List<String> falseLiterals, String detail) {

  public ValidationFailure {
    Objects.requireNonNull(kind, "kind");
    Objects.requireNonNull(step, "step");
    falseLiterals = List.copyOf(falseLiterals);
    Objects.requireNonNull(detail, "detail");
    if (stepNumber < 0 || (stepNumber == 0) != step.isEmpty()) {
      throw new IllegalArgumentException("a step failure needs a step number >= 1 and its step");
    }
  }

  /**
   * One line for people, e.g. {@code step 3 (move a b c): precondition not satisfied: (clear c) is false}
   * or {@code the plan ends without reaching the goal: (on a b) is false}.
   */
  public String describe() {
    StringBuilder text = new StringBuilder();
    if (step.isPresent()) {
      text.append("step ").append(stepNumber).append(' ').append(step.get()).append(": ");
    }
    text.append(switch (kind) {
      case UNKNOWN_ACTION -> "unknown action";
      case WRONG_ARITY -> "wrong number of arguments";
      case UNKNOWN_OBJECT -> "unknown object";
      case WRONG_TYPE -> "argument of the wrong type";
      case PRECONDITION_FALSE -> "precondition not satisfied";
      case UNDEFINED_VALUE -> "undefined value";
      case ARITHMETIC_ERROR -> "arithmetic error";
      case CONFLICTING_EFFECTS -> "conflicting effects";
      case GOAL_NOT_SATISFIED -> "the plan ends without reaching the goal";
    });
    if (!falseLiterals.isEmpty()) {
      text.append(": ").append(String.join(", ", falseLiterals))
          .append(falseLiterals.size() == 1 ? " is false" : " are false");
    }
    if (!detail.isEmpty()) {
      text.append(falseLiterals.isEmpty() ? ": " : " (").append(detail)
          .append(falseLiterals.isEmpty() ? "" : ")");
    }
    return text.toString();
  }
}
