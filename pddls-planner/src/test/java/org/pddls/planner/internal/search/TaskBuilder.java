package org.pddls.planner.internal.search;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.BitSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import org.pddls.planner.internal.task.Condition;
import org.pddls.planner.internal.task.ConditionalEffect;
import org.pddls.planner.internal.task.GroundAction;
import org.pddls.planner.internal.task.GroundTask;
import org.pddls.planner.internal.task.NumericCondition;
import org.pddls.planner.internal.task.NumericEffect;
import org.pddls.planner.internal.task.NumericExpr;

/** Builds small ground tasks by name: facts and numeric variables get ids on first mention. */
final class TaskBuilder {

  private final Map<String, Integer> facts = new LinkedHashMap<>();
  private final Map<String, Integer> variables = new LinkedHashMap<>();
  private final Map<String, Double> initialValues = new LinkedHashMap<>();
  private final BitSet initial = new BitSet();
  private final List<GroundAction> actions = new ArrayList<>();
  private Condition goal = Condition.TRUE;
  private boolean unitCost = true;

  int fact(String name) {
    return facts.computeIfAbsent(name, n -> facts.size());
  }

  int variable(String name) {
    return variables.computeIfAbsent(name, n -> variables.size());
  }

  TaskBuilder init(String... trueFacts) {
    for (String f : trueFacts) {
      initial.set(fact(f));
    }
    return this;
  }

  TaskBuilder value(String variable, double value) {
    variable(variable);
    initialValues.put(variable, value);
    return this;
  }

  TaskBuilder goal(String... positive) {
    goal = new Condition(ids(positive), new int[0], List.of());
    return this;
  }

  TaskBuilder goal(Condition condition) {
    goal = condition;
    return this;
  }

  ActionBuilder action(String name, String... arguments) {
    return new ActionBuilder(name, List.of(arguments));
  }

  int[] ids(String... names) {
    TreeSet<Integer> sorted = new TreeSet<>();
    for (String n : names) {
      sorted.add(fact(n));
    }
    return sorted.stream().mapToInt(Integer::intValue).toArray();
  }

  Condition when(String[] positive, String... negative) {
    return new Condition(ids(positive), ids(negative), List.of());
  }

  NumericCondition compare(NumericCondition.Comparator comparator, String variable, double value) {
    return new NumericCondition(comparator, new NumericExpr.Variable(variable(variable)),
        new NumericExpr.Constant(value));
  }

  GroundTask build() {
    double[] values = new double[variables.size()];
    Arrays.fill(values, Double.NaN);
    initialValues.forEach((v, x) -> values[variables.get(v)] = x);
    return new GroundTask(List.copyOf(facts.keySet()), List.copyOf(variables.keySet()), initial, values,
        actions, goal, unitCost);
  }

  final class ActionBuilder {
    private final String name;
    private final List<String> arguments;
    private String[] pre = {};
    private String[] preNegative = {};
    private final List<NumericCondition> preNumeric = new ArrayList<>();
    private final List<ConditionalEffect> effects = new ArrayList<>();
    private String[] add = {};
    private String[] delete = {};
    private final List<NumericEffect> numeric = new ArrayList<>();
    private NumericExpr cost = new NumericExpr.Constant(1);

    private ActionBuilder(String name, List<String> arguments) {
      this.name = name;
      this.arguments = arguments;
    }

    ActionBuilder pre(String... facts) {
      pre = facts;
      return this;
    }

    ActionBuilder not(String... facts) {
      preNegative = facts;
      return this;
    }

    ActionBuilder pre(NumericCondition condition) {
      preNumeric.add(condition);
      return this;
    }

    ActionBuilder add(String... facts) {
      add = facts;
      return this;
    }

    ActionBuilder del(String... facts) {
      delete = facts;
      return this;
    }

    ActionBuilder update(NumericEffect.Kind kind, String variable, NumericExpr value) {
      numeric.add(new NumericEffect(kind, variable(variable), value));
      return this;
    }

    ActionBuilder when(Condition condition, String[] adds, String... deletes) {
      effects.add(new ConditionalEffect(condition, ids(adds), ids(deletes), List.of()));
      return this;
    }

    ActionBuilder cost(double value) {
      cost = new NumericExpr.Constant(value);
      if (value != 1) {
        unitCost = false;
      }
      return this;
    }

    ActionBuilder cost(NumericExpr expression) {
      cost = expression;
      unitCost = false;
      return this;
    }

    TaskBuilder done() {
      List<ConditionalEffect> all = new ArrayList<>();
      all.add(new ConditionalEffect(Condition.TRUE, ids(add), ids(delete), numeric));
      all.addAll(effects);
      actions.add(new GroundAction(name, arguments,
          new Condition(ids(pre), ids(preNegative), preNumeric), all, cost, false));
      return TaskBuilder.this;
    }
  }
}
