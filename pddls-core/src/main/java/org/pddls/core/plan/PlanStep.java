package org.pddls.core.plan;

import java.util.List;
import java.util.Objects;
import org.pddls.core.model.PddlNames;

/**
 * One step of a sequential plan: a ground action, named as in the domain, with its object arguments in
 * parameter order. Names compare case-insensitively, as PDDL names do, so a step read back from a
 * planner that lower-cases names equals the step the planner was asked about.
 */
public record PlanStep(String action, List<String> arguments) {

  public PlanStep {
    Objects.requireNonNull(action, "action");
    if (action.isBlank()) {
      throw new IllegalArgumentException("an action name must not be blank");
    }
    arguments = List.copyOf(arguments);
  }

  public static PlanStep of(String action, String... arguments) {
    return new PlanStep(action, List.of(arguments));
  }

  /** The step as IPC plan text writes it: {@code (action arg1 arg2)}. */
  @Override
  public String toString() {
    StringBuilder text = new StringBuilder("(").append(action);
    for (String argument : arguments) {
      text.append(' ').append(argument);
    }
    return text.append(')').toString();
  }

  @Override
  public boolean equals(Object other) {
    if (!(other instanceof PlanStep step) || step.arguments.size() != arguments.size()) {
      return false;
    }
    if (!PddlNames.same(step.action, action)) {
      return false;
    }
    for (int i = 0; i < arguments.size(); i++) {
      if (!PddlNames.same(step.arguments.get(i), arguments.get(i))) {
        return false;
      }
    }
    return true;
  }

  @Override
  public int hashCode() {
    int hash = PddlNames.key(action).hashCode();
    for (String argument : arguments) {
      hash = 31 * hash + PddlNames.key(argument).hashCode();
    }
    return hash;
  }
}
