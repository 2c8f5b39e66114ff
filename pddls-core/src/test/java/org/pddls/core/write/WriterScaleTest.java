package org.pddls.core.write;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.pddls.core.model.And;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Formula;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.Problem;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.TypedName;

/** Writing is linear: a million init atoms and a million-conjunct goal in a few seconds of CPU at most. */
@Tag("slow")
class WriterScaleTest {

  static Problem largeProblem(int atoms) {
    Problem.Builder b = Problem.builder("large", "d");
    List<InitElement> init = new ArrayList<>(atoms);
    List<Formula> goal = new ArrayList<>(atoms);
    for (int i = 0; i < 1000; i++) {
      b.object(TypedName.of("o" + i, "thing"));
    }
    for (int i = 0; i < atoms; i++) {
      Atom a =
          new Atom(
              "link", List.of(ObjectName.of("o" + (i % 1000)), ObjectName.of("o" + (i / 1000 % 1000))), SourceSpan.NONE);
      init.add(a);
      goal.add(a);
    }
    return b.init(init).goal(new And(goal, SourceSpan.NONE)).build();
  }

  @Test
  void writesAMillionAtomsInLinearTime() {
    PddlWriter writer = PddlWriter.create(WriterSettings.PDDLS);
    writer.write(largeProblem(100_000)); // warm-up
    long small = time(writer, largeProblem(100_000));
    Problem large = largeProblem(1_000_000);
    long start = cpuNanos();
    StringBuilder sb = new StringBuilder();
    writer.write(large, sb);
    long millis = (cpuNanos() - start) / 1_000_000;
    System.out.printf("writer: 1M init atoms + 1M goal conjuncts, %d MB in %d ms CPU (100k: %d ms)%n",
        sb.length() >> 20, millis, small);
    assertTrue(sb.chars().filter(c -> c == '\n').count() > 2_000_000, "one element per line");
    assertTrue(millis < 10_000, "took " + millis + " ms");
    assertTrue(millis < Math.max(20 * small, 2_000), "1M: " + millis + " ms, 100k: " + small + " ms");
  }

  private static long time(PddlWriter writer, Problem p) {
    long start = cpuNanos();
    writer.write(p);
    return (cpuNanos() - start) / 1_000_000;
  }

  /** CPU time of this thread: the build machine is shared, wall time would measure the neighbours. */
  static long cpuNanos() {
    return java.lang.management.ManagementFactory.getThreadMXBean().getCurrentThreadCpuTime();
  }
}
