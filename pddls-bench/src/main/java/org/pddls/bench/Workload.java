package org.pddls.bench;

/**
 * One unit of timed work for the {@link Harness}: a parse, a resolution, ... Returns what it built, which the
 * harness keeps alive until the clock stops so the JIT cannot drop the work.
 */
@FunctionalInterface
public interface Workload {

  Object run() throws Exception;
}
