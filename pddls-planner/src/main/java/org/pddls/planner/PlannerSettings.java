package org.pddls.planner;

import java.time.Duration;
import java.util.Objects;

/**
 * Typed settings of the embedded planner, built by {@link #builder()}; the defaults suit a robot's
 * control loop: greedy search, 60 s, at most 5 million stored states.
 */
public final class PlannerSettings {

  public static final PlannerSettings DEFAULT = builder().build();

  private final SearchAlgorithm search;
  private final double weight;
  private final Duration timeout;
  private final long maxStates;

  private PlannerSettings(Builder builder) {
    this.search = builder.search;
    this.weight = builder.weight;
    this.timeout = builder.timeout;
    this.maxStates = builder.maxStates;
  }

  public static Builder builder() {
    return new Builder();
  }

  public SearchAlgorithm search() {
    return search;
  }

  /** The weight of h in weighted A* (f = g + w·h); ignored by the other searches. */
  public double weight() {
    return weight;
  }

  public Duration timeout() {
    return timeout;
  }

  /** The most states the search stores before it answers {@link PlanningResult.NoPlanReason#MEMORY_LIMIT}. */
  public long maxStates() {
    return maxStates;
  }

  public Builder toBuilder() {
    return new Builder().search(search).weight(weight).timeout(timeout).maxStates(maxStates);
  }

  public static final class Builder {
    private SearchAlgorithm search = SearchAlgorithm.GREEDY;
    private double weight = 2.0;
    private Duration timeout = Duration.ofSeconds(60);
    private long maxStates = 5_000_000;

    private Builder() {}

    public Builder search(SearchAlgorithm search) {
      this.search = Objects.requireNonNull(search, "search");
      return this;
    }

    public Builder weight(double weight) {
      if (!(weight >= 1.0)) {
        throw new IllegalArgumentException("the weight must be at least 1, got " + weight);
      }
      this.weight = weight;
      return this;
    }

    public Builder timeout(Duration timeout) {
      if (timeout.isNegative() || timeout.isZero()) {
        throw new IllegalArgumentException("the timeout must be positive, got " + timeout);
      }
      this.timeout = timeout;
      return this;
    }

    public Builder maxStates(long maxStates) {
      if (maxStates < 1) {
        throw new IllegalArgumentException("maxStates must be positive, got " + maxStates);
      }
      this.maxStates = maxStates;
      return this;
    }

    public PlannerSettings build() {
      return new PlannerSettings(this);
    }
  }
}
