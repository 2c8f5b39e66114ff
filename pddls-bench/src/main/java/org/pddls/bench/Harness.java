package org.pddls.bench;

import java.lang.management.ManagementFactory;
import java.util.ArrayList;
import java.util.List;

/**
 * Times contenders on one case in the running JVM. Each contender warms up (JIT, ANTLR's DFA cache) until
 * both the least iterations and the least time are reached; then the measured iterations take turns, one
 * iteration of each contender per round, so that a change of machine load during the case hits every
 * contender alike (the machine is shared). Every iteration follows an untimed {@code System.gc()}, so one
 * iteration's garbage is not collected on another's clock. Results stay in a field until the clock stops,
 * so the JIT cannot drop the work.
 */
public final class Harness {

  private final HarnessSettings settings;
  private final com.sun.management.ThreadMXBean threads =
      (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
  private Object sink;

  public Harness(HarnessSettings settings) {
    this.settings = settings;
  }

  public List<Measurement> measure(List<ParserContender> contenders, BenchCase input) throws Exception {
    int n = contenders.size();
    long[] batch = new long[n];
    for (int c = 0; c < n; c++) {
      batch[c] = warmUp(contenders.get(c), input);
    }
    double[][] nanosPerParse = new double[n][settings.iterations()];
    long[] allocated = new long[n];
    for (int i = 0; i < settings.iterations(); i++) {
      for (int c = 0; c < n; c++) {
        System.gc();
        long allocBefore = threads.getCurrentThreadAllocatedBytes();
        long start = System.nanoTime();
        for (long k = 0; k < batch[c]; k++) {
          sink = contenders.get(c).parse(input);
        }
        long elapsed = System.nanoTime() - start;
        allocated[c] += threads.getCurrentThreadAllocatedBytes() - allocBefore;
        sink = null;
        nanosPerParse[c][i] = (double) elapsed / batch[c];
      }
    }
    List<Measurement> out = new ArrayList<>();
    for (int c = 0; c < n; c++) {
      out.add(new Measurement(contenders.get(c).name(), input, nanosPerParse[c], batch[c],
          (double) allocated[c] / (batch[c] * (long) settings.iterations())));
    }
    return out;
  }

  /** Warms up; returns how many parses one measured iteration needs to last the least iteration time. */
  private long warmUp(ParserContender contender, BenchCase input) throws Exception {
    long warmupEnd = System.nanoTime() + settings.warmupMillis() * 1_000_000;
    long oneParse = Long.MAX_VALUE;
    for (int i = 0; i < settings.warmupIterations() || System.nanoTime() < warmupEnd; i++) {
      long start = System.nanoTime();
      sink = contender.parse(input);
      oneParse = Math.min(oneParse, System.nanoTime() - start);
      sink = null;
    }
    return Math.max(1, settings.minIterationMillis() * 1_000_000 / Math.max(1, oneParse));
  }
}
