package org.pddls.planner.validate.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.planner.validate.FailureKind;

/**
 * What one step changes, gathered entirely in the state before the step (every condition and every
 * right-hand side read there) and then applied at once: deletes before adds, so an atom both deleted and
 * added stays true; numeric updates of one fluent combine (two increases add up).
 */
final class StepChanges {
  private record Fact(int predicate, Tuple arguments) {}

  /** One numeric effect with its value already computed in the state before. */
  private record Update(String operator, State.FluentKey fluent, double value, String text) {}

  private final List<Fact> adds = new ArrayList<>();
  private final List<Fact> deletes = new ArrayList<>();
  private final List<Update> updates = new ArrayList<>();

  void add(int predicate, Tuple arguments) {
    adds.add(new Fact(predicate, arguments));
  }

  void delete(int predicate, Tuple arguments) {
    deletes.add(new Fact(predicate, arguments));
  }

  /** {@code text} names the fluent in messages, e.g. {@code (fuel t1)}. */
  void update(String operator, State.FluentKey fluent, double value, String text) {
    updates.add(new Update(operator, fluent, value, text));
  }

  void applyTo(State state) {
    Map<State.FluentKey, Double> values = new HashMap<>();
    Map<State.FluentKey, Double> assigned = new HashMap<>();
    for (Update update : updates) {
      Double before = values.containsKey(update.fluent()) ? values.get(update.fluent()) : state.value(update.fluent());
      double after;
      if (update.operator().equals("assign")) {
        Double earlier = assigned.put(update.fluent(), update.value());
        if (earlier != null && earlier != update.value()) {
          throw new EvaluationException(FailureKind.CONFLICTING_EFFECTS, List.of(), update.text()
              + " is assigned both " + FormulaText.number(earlier) + " and " + FormulaText.number(update.value()));
        }
        after = update.value();
      } else {
        if (before == null) {
          throw new EvaluationException(FailureKind.UNDEFINED_VALUE, List.of(),
              update.text() + " has no value to " + update.operator());
        }
        after = switch (update.operator()) {
          case "increase" -> before + update.value();
          case "decrease" -> before - update.value();
          case "scale-up" -> before * update.value();
          case "scale-down" -> {
            if (update.value() == 0) {
              throw new EvaluationException(FailureKind.ARITHMETIC_ERROR, List.of(),
                  update.text() + " is scaled down by 0");
            }
            yield before / update.value();
          }
          default -> throw new IllegalStateException("unknown update " + update.operator());
        };
      }
      values.put(update.fluent(), after);
    }
    for (Fact fact : deletes) {
      state.delete(fact.predicate(), fact.arguments());
    }
    for (Fact fact : adds) {
      state.add(fact.predicate(), fact.arguments());
    }
    values.forEach(state::set);
  }
}
