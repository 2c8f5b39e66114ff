package org.pddls.planner.internal.search;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.pddls.planner.internal.Deadline;

class LandmarkCountHeuristicTest {

  /** One road s-a-b-t, and with {@code fork} a second one s-c-t. */
  private static TaskBuilder roads(boolean fork) {
    TaskBuilder t = new TaskBuilder().init("(at s)").goal("(at t)");
    move(t, "s", "a");
    move(t, "a", "b");
    move(t, "b", "t");
    if (fork) {
      move(t, "s", "c");
      move(t, "c", "t");
    }
    return t;
  }

  private static void move(TaskBuilder t, String from, String to) {
    t.action("move", from, to).pre("(at " + from + ")").add("(at " + to + ")").del("(at " + from + ")").done();
  }

  private static LandmarkGraph graph(CompiledTask task) {
    RelaxedTask relaxed = new RelaxedTask(task);
    return LandmarkGraph.build(relaxed, task.initialWords, Deadline.none());
  }

  private static int landmark(LandmarkGraph graph, int fact) {
    for (int i = 0; i < graph.size(); i++) {
      if (graph.fact[i] == fact) {
        return i;
      }
    }
    return -1;
  }

  private static boolean ordered(LandmarkGraph graph, int before, int after) {
    return Arrays.stream(graph.child, graph.childStart[before], graph.childStart[before + 1]).anyMatch(c -> c == after);
  }

  @Test
  void everyPlaceOnTheOnlyRoadIsALandmarkOrderedAlongIt() {
    TaskBuilder t = roads(false);
    LandmarkGraph graph = graph(new CompiledTask(t.build()));
    int s = landmark(graph, t.fact("(at s)"));
    int a = landmark(graph, t.fact("(at a)"));
    int b = landmark(graph, t.fact("(at b)"));
    int goal = landmark(graph, t.fact("(at t)"));
    assertEquals(4, graph.size());
    assertTrue(graph.goal[goal]);
    assertFalse(graph.goal[a]);
    assertTrue(ordered(graph, s, a));
    assertTrue(ordered(graph, a, b));
    assertTrue(ordered(graph, b, goal));
    assertFalse(ordered(graph, goal, b));
  }

  @Test
  void placesOnOneOfTwoRoadsAreNoLandmarks() {
    TaskBuilder t = roads(true);
    LandmarkGraph graph = graph(new CompiledTask(t.build()));
    assertEquals(-1, landmark(graph, t.fact("(at a)")));
    assertEquals(-1, landmark(graph, t.fact("(at c)")));
    assertTrue(landmark(graph, t.fact("(at t)")) >= 0);
  }

  @Test
  void countsTheLandmarksNotReachedOnThePathAndPrefersTheActionsThatReachOne() {
    TaskBuilder t = roads(false);
    CompiledTask task = new CompiledTask(t.build());
    RelaxedTask relaxed = new RelaxedTask(task);
    LandmarkCountHeuristic h = new LandmarkCountHeuristic(relaxed, LandmarkGraph.build(relaxed, task.initialWords, Deadline.none()));
    long[] state = task.initialWords.clone();
    assertEquals(3, h.evaluate(state, null)); // a, b, t
    long[] initialReached = h.reached();
    assertTrue(h.isPreferred(actionNamed(task, "s", "a")));
    assertFalse(h.isPreferred(actionNamed(task, "a", "b")));

    long[] atA = new long[state.length];
    set(atA, t.fact("(at a)"));
    assertEquals(2, h.evaluate(atA, initialReached), "s was reached and is not needed again");
    long[] reachedAtA = h.reached();
    assertTrue(h.isPreferred(actionNamed(task, "a", "b")));
    long[] atB = new long[state.length];
    set(atB, t.fact("(at b)"));
    assertEquals(1, h.evaluate(atB, reachedAtA), "only t is left");
    assertEquals(3, h.evaluate(atB, initialReached), "a path that did not pass a: a and t to reach, s needed again before a");
    assertEquals(3, h.evaluate(state, reachedAtA), "back at s: a is needed again before b");
  }

  @Test
  void aGoalLandmarkReachedAndLostCountsAgain() {
    TaskBuilder t = new TaskBuilder().init("(at s)").goal("(at s)", "(seen t)");
    move(t, "s", "t");
    move(t, "t", "s");
    t.action("look", "t").pre("(at t)").add("(seen t)").done();
    CompiledTask task = new CompiledTask(t.build());
    RelaxedTask relaxed = new RelaxedTask(task);
    LandmarkCountHeuristic h = new LandmarkCountHeuristic(relaxed, LandmarkGraph.build(relaxed, task.initialWords, Deadline.none()));
    assertEquals(2, h.evaluate(task.initialWords.clone(), null)); // at t, seen t
    long[] atT = new long[task.initialWords.length];
    set(atT, t.fact("(at t)"));
    assertEquals(2, h.evaluate(atT, h.reached()), "seen t, and the goal at s again");
  }

  private static int actionNamed(CompiledTask task, String... arguments) {
    for (int a = 0; a < task.actionCount; a++) {
      if (task.task.actions().get(a).arguments().equals(java.util.List.of(arguments))) {
        return a;
      }
    }
    throw new AssertionError("no action " + Arrays.toString(arguments));
  }

  private static void set(long[] words, int f) {
    words[f >>> 6] |= 1L << f;
  }
}
