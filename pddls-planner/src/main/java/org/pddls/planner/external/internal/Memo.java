package org.pddls.planner.external.internal;

import java.util.function.Supplier;

/**
 * A value computed once, on first use, by any thread. Locating a planner starts a Python process; a
 * planner called for every problem of a benchmark should pay for that once, not per problem.
 */
public final class Memo<T> implements Supplier<T> {

  private final Supplier<T> compute;
  private volatile T value;

  public Memo(Supplier<T> compute) {
    this.compute = compute;
  }

  @Override
  public T get() {
    T result = value;
    if (result == null) {
      synchronized (this) {
        result = value;
        if (result == null) {
          result = compute.get();
          value = result;
        }
      }
    }
    return result;
  }
}
