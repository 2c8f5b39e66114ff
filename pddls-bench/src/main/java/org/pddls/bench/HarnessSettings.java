package org.pddls.bench;

/**
 * How long to warm up and measure: the parser benchmark's throughput iterations ({@link Harness#measure}) and
 * the resolve benchmark's latency samples ({@link Harness#sample}).
 *
 * @param warmupIterations least warm-up iterations per contender and case
 * @param warmupMillis least warm-up time per contender and case (whichever is longer)
 * @param iterations measured iterations (throughput: each preceded by a full GC that is not timed; latency:
 *     the most single runs sampled)
 * @param minIterationMillis throughput only: an iteration repeats the parse until it lasts this long, so
 *     that small inputs are not timed at the resolution of the clock
 */
public record HarnessSettings(int warmupIterations, long warmupMillis, int iterations,
    long minIterationMillis) {

  public static final HarnessSettings DEFAULT = new HarnessSettings(2, 3_000, 5, 200);
}
