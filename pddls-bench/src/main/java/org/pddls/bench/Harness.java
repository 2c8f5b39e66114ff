package org.pddls.bench;

import java.lang.management.ManagementFactory;
import java.util.ArrayList;
import java.util.List;

/**
 * Times work in the running JVM. Two modes share the warm-up rule (at least the least iterations and the
 * least time, so the JIT and the libraries' caches are warm):
 * <ul>
 *   <li>{@link #measure}: throughput of parser contenders on one case. The measured iterations take turns,
 *       one iteration of each contender per round, so that a change of machine load during the case hits
 *       every contender alike (the machine is shared). Every iteration follows an untimed {@code
 *       System.gc()}, so one iteration's garbage is not collected on another's clock, and repeats the work
 *       until it lasts the least iteration time (small inputs are not timed at the clock's resolution).
 *   <li>{@link #sample}: latency of single runs (p50/p95 of a resolver's {@code resolve()}). No forced GC:
 *       the pauses a run's garbage causes belong to the latency a caller sees.
 * </ul>
 * Results stay in a field until the clock stops, so the JIT cannot drop the work.
 */
public final class Harness {

  private final HarnessSettings settings;
  private final com.sun.management.ThreadMXBean threads =
      (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
  private Object sink;

  public Harness(HarnessSettings settings) {
    this.settings = settings;
  }

  public HarnessSettings settings() {
    return settings;
  }

  public List<Measurement> measure(List<ParserContender> contenders, BenchCase input) throws Exception {
    int n = contenders.size();
    List<Workload> work = contenders.stream().<Workload>map(c -> () -> c.parse(input)).toList();
    long[] batch = new long[n];
    for (int c = 0; c < n; c++) {
      batch[c] = Math.max(1, settings.minIterationMillis() * 1_000_000 / Math.max(1, warmUp(work.get(c))));
    }
    double[][] nanosPerParse = new double[n][settings.iterations()];
    long[] allocated = new long[n];
    for (int i = 0; i < settings.iterations(); i++) {
      for (int c = 0; c < n; c++) {
        System.gc();
        long allocBefore = threads.getCurrentThreadAllocatedBytes();
        long start = System.nanoTime();
        for (long k = 0; k < batch[c]; k++) {
          sink = work.get(c).run();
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

  /**
   * Warms {@code work} up, then times up to {@link HarnessSettings#iterations()} single runs; stops earlier
   * once {@code budgetMillis} of measured time is spent and at least {@code minSamples} runs are taken (large
   * inputs whose one run takes seconds).
   */
  public Samples sample(Workload work, long budgetMillis, int minSamples) throws Exception {
    warmUp(work);
    List<Double> taken = new ArrayList<>();
    long spent = 0;
    while (taken.size() < settings.iterations()
        && (taken.size() < minSamples || spent < budgetMillis * 1_000_000)) {
      long start = System.nanoTime();
      sink = work.run();
      long elapsed = System.nanoTime() - start;
      sink = null;
      spent += elapsed;
      taken.add((double) elapsed);
    }
    return new Samples(taken.stream().mapToDouble(Double::doubleValue).toArray());
  }

  /** Warms up; returns the fastest single run seen (nanoseconds). */
  private long warmUp(Workload work) throws Exception {
    long warmupEnd = System.nanoTime() + settings.warmupMillis() * 1_000_000;
    long oneRun = Long.MAX_VALUE;
    for (int i = 0; i < settings.warmupIterations() || System.nanoTime() < warmupEnd; i++) {
      long start = System.nanoTime();
      sink = work.run();
      oneRun = Math.min(oneRun, System.nanoTime() - start);
      sink = null;
    }
    return oneRun;
  }
}
