package org.pddls.planner.internal.task;

import java.util.List;
import java.util.Objects;

/** When {@code condition} holds in the state before the action: delete, add, update (simple effects have {@link Condition#TRUE}). */
public record ConditionalEffect(Condition condition, int[] add, int[] delete, List<NumericEffect> numeric) {

  public ConditionalEffect {
    Objects.requireNonNull(condition, "condition");
    add = add.clone();
    delete = delete.clone();
    numeric = List.copyOf(numeric);
  }
}
