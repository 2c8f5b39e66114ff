package org.pddls.planner.internal.search;

import java.util.List;
import org.pddls.planner.internal.task.Condition;
import org.pddls.planner.internal.task.GroundTask;
import org.pddls.planner.internal.task.NumericCondition.Comparator;
import org.pddls.planner.internal.task.NumericEffect;
import org.pddls.planner.internal.task.NumericExpr;

/** Small ground tasks with known answers, shared by the search tests. */
final class Tasks {

  private Tasks() {}

  /** Blocks world, a tower b1 on b2 ... on bn reversed; the optimum is 2n (every block moves once). */
  static GroundTask reverseTower(int n) {
    TaskBuilder t = new TaskBuilder();
    t.init("(handempty)", "(clear b1)", "(ontable b" + n + ")");
    for (int i = 1; i < n; i++) {
      t.init("(on b" + i + " b" + (i + 1) + ")");
    }
    String[] goal = new String[n];
    goal[0] = "(ontable b1)";
    for (int i = 2; i <= n; i++) {
      goal[i - 1] = "(on b" + i + " b" + (i - 1) + ")";
    }
    t.goal(goal);
    for (int i = 1; i <= n; i++) {
      String x = "b" + i;
      t.action("pick-up", x).pre("(clear " + x + ")", "(ontable " + x + ")", "(handempty)")
          .add("(holding " + x + ")").del("(clear " + x + ")", "(ontable " + x + ")", "(handempty)").done();
      t.action("put-down", x).pre("(holding " + x + ")")
          .add("(clear " + x + ")", "(ontable " + x + ")", "(handempty)").del("(holding " + x + ")").done();
      for (int j = 1; j <= n; j++) {
        if (i == j) {
          continue;
        }
        String y = "b" + j;
        t.action("stack", x, y).pre("(holding " + x + ")", "(clear " + y + ")")
            .add("(on " + x + " " + y + ")", "(clear " + x + ")", "(handempty)")
            .del("(holding " + x + ")", "(clear " + y + ")").done();
        t.action("unstack", x, y).pre("(on " + x + " " + y + ")", "(clear " + x + ")", "(handempty)")
            .add("(holding " + x + ")", "(clear " + y + ")")
            .del("(on " + x + " " + y + ")", "(clear " + x + ")", "(handempty)").done();
      }
    }
    return t.build();
  }

  /**
   * Roads with costs: s-a 1, a-t 10 (two steps, cost 11) or s-b-c-t at 2 each (three steps, cost 6);
   * a zero-cost horn toggles a flag back and forth. Optimum 6.
   */
  static GroundTask roads() {
    TaskBuilder t = new TaskBuilder().init("(at s)", "(quiet)").goal("(at t)");
    road(t, "s", "a", 1);
    road(t, "a", "t", 10);
    road(t, "s", "b", 2);
    road(t, "b", "c", 2);
    road(t, "c", "t", 2);
    t.action("honk").pre("(quiet)").add("(loud)").del("(quiet)").cost(0).done();
    t.action("hush").pre("(loud)").add("(quiet)").del("(loud)").cost(0).done();
    return t.build();
  }

  private static void road(TaskBuilder t, String from, String to, double cost) {
    t.action("drive", from, to).pre("(at " + from + ")").add("(at " + to + ")").del("(at " + from + ")")
        .cost(cost).done();
    t.action("drive", to, from).pre("(at " + to + ")").add("(at " + from + ")").del("(at " + to + ")")
        .cost(cost).done();
  }

  /** Every action is free and undoes another: a plan costs 0, and zero-cost cycles must not trap the search. */
  static GroundTask freeCycle() {
    TaskBuilder t = new TaskBuilder().init("(at a)").goal("(at c)", "(seen b)");
    String[] ring = {"a", "b", "c"};
    for (int i = 0; i < ring.length; i++) {
      String from = ring[i];
      String to = ring[(i + 1) % ring.length];
      t.action("step", from, to).pre("(at " + from + ")").add("(at " + to + ")", "(seen " + to + ")")
          .del("(at " + from + ")").cost(0).done();
      t.action("back", to, from).pre("(at " + to + ")").add("(at " + from + ")").del("(at " + to + ")")
          .cost(0).done();
    }
    return t.build();
  }

  /** Reachable ignoring deletes, yet p can be spent only once, on q or on r. */
  static GroundTask forkInTheRoad() {
    return new TaskBuilder().init("(p)").goal("(q)", "(r)")
        .action("left").pre("(p)").add("(q)").del("(p)").done()
        .action("right").pre("(p)").add("(r)").del("(p)").done()
        .build();
  }

  /** The goal fact has no achiever at all. */
  static GroundTask noAchiever() {
    TaskBuilder t = new TaskBuilder().init("(p)");
    t.fact("(never)");
    return t.goal("(never)").action("idle").pre("(p)").add("(q)").done().build();
  }

  /** n independent switches (2^n states) plus {@link #forkInTheRoad()}: big and unsolvable. */
  static GroundTask switchesAndFork(int n) {
    TaskBuilder t = new TaskBuilder().init("(p)").goal("(q)", "(r)")
        .action("left").pre("(p)").add("(q)").del("(p)").done()
        .action("right").pre("(p)").add("(r)").del("(p)").done();
    for (int i = 0; i < n; i++) {
      String on = "(on s" + i + ")";
      t.action("switch-on", "s" + i).not(on).add(on).done();
      t.action("switch-off", "s" + i).pre(on).del(on).done();
    }
    return t.build();
  }

  /**
   * A briefcase carries what is in it (conditional effects): o1 must go to l2, o2 to l3, and the
   * briefcase back home to l1.
   */
  static GroundTask briefcase() {
    TaskBuilder t = new TaskBuilder().init("(at-b l1)", "(at o1 l1)", "(at o2 l1)")
        .goal("(at o1 l2)", "(at o2 l3)", "(at-b l1)");
    String[] places = {"l1", "l2", "l3"};
    String[] objects = {"o1", "o2"};
    for (String o : objects) {
      for (String l : places) {
        t.action("put-in", o, l).pre("(at-b " + l + ")", "(at " + o + " " + l + ")").not("(in " + o + ")")
            .add("(in " + o + ")").done();
      }
      t.action("take-out", o).pre("(in " + o + ")").del("(in " + o + ")").done();
    }
    for (String from : places) {
      for (String to : places) {
        if (from.equals(to)) {
          continue;
        }
        TaskBuilder.ActionBuilder move = t.action("move", from, to).pre("(at-b " + from + ")")
            .add("(at-b " + to + ")").del("(at-b " + from + ")");
        for (String o : objects) {
          move.when(t.when(new String[] {"(in " + o + ")", "(at " + o + " " + from + ")"}),
              new String[] {"(at " + o + " " + to + ")"}, "(at " + o + " " + from + ")");
        }
        move.done();
      }
    }
    return t.build();
  }

  /** One action deletes and adds p (p must hold afterwards) and adds q. */
  static GroundTask deleteThenAdd() {
    return new TaskBuilder().init("(p)").goal("(p)", "(q)")
        .action("refresh").pre("(p)").add("(p)", "(q)").del("(p)").done()
        .build();
  }

  /** c starts at 0; inc adds 1 (while c < 10), dbl doubles (when c ≥ 1); the goal c = 8 takes 4 steps at best. */
  static GroundTask counterToEight() {
    TaskBuilder t = new TaskBuilder().value("c", 0);
    return t.goal(new Condition(new int[0], new int[0],
            List.of(t.compare(Comparator.EQUAL, "c", 8))))
        .action("inc").pre(t.compare(Comparator.LESS, "c", 10))
        .update(NumericEffect.Kind.INCREASE, "c", new NumericExpr.Constant(1)).done()
        .action("dbl").pre(t.compare(Comparator.GREATER_OR_EQUAL, "c", 1))
        .update(NumericEffect.Kind.SCALE_UP, "c", new NumericExpr.Constant(2)).done()
        .build();
  }

  /**
   * A fact goal behind a numeric precondition: done needs c ≥ 3. The cheap route reads an undefined
   * variable (in its effect, or in its cost), which makes it inapplicable; the costly inc must be used (3 × 5 + 1).
   */
  static GroundTask undefinedShortcut() {
    TaskBuilder t = new TaskBuilder().value("c", 0);
    t.variable("(undefined)");
    NumericExpr undefined = new NumericExpr.Variable(t.variable("(undefined)"));
    return t.goal("(done)")
        .action("finish").pre(t.compare(Comparator.GREATER_OR_EQUAL, "c", 3))
        .add("(done)").done()
        .action("leap").update(NumericEffect.Kind.INCREASE, "c", undefined).cost(0).done()
        .action("hop").update(NumericEffect.Kind.INCREASE, "c", new NumericExpr.Constant(3)).cost(undefined).done()
        .action("inc").update(NumericEffect.Kind.INCREASE, "c", new NumericExpr.Constant(1)).cost(5).done()
        .build();
  }
}
