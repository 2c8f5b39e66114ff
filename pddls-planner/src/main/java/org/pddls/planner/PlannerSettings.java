package org.pddls.planner;

import java.time.Duration;
import java.util.Objects;
import java.util.function.BooleanSupplier;

/**
 * Typed settings of the embedded planner, built by {@link #builder()}; the defaults suit a robot's
 * control loop: lama-first's search, 60 s, the search's memory at most {@value #DEFAULT_MEMORY_SHARE} of the
 * heap, no limit on the number of stored states.
 */
public final class PlannerSettings {

  /**
   * The search when none is chosen: lama-first's ({@link SearchAlgorithm#LAMA}), which solves every corpus
   * problem the greedy search with h_FF alone solves, and more.
   */
  public static final SearchAlgorithm DEFAULT_SEARCH = SearchAlgorithm.LAMA;

  /** The share of the JVM's maximum heap the search may fill by default. */
  public static final double DEFAULT_MEMORY_SHARE = 0.75;
  /** No limit on the number of stored states. */
  public static final long UNLIMITED_STATES = Long.MAX_VALUE;

  public static final PlannerSettings DEFAULT = builder().build();

  private final SearchAlgorithm search;
  private final double weight;
  private final Duration timeout;
  private final long maxStates;
  private final long maxMemory;
  private final boolean anytime;
  private final java.util.function.Consumer<org.pddls.core.plan.Plan> betterPlans;
  private final BooleanSupplier cancelled;

  private PlannerSettings(Builder builder) {
    this.search = builder.search;
    this.weight = builder.weight;
    this.timeout = builder.timeout;
    this.maxStates = builder.maxStates;
    this.maxMemory = builder.maxMemory;
    this.anytime = builder.anytime;
    this.betterPlans = builder.betterPlans;
    this.cancelled = builder.cancelled;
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

  /**
   * The most states the search stores before it answers {@link PlanningResult.NoPlanReason#MEMORY_LIMIT};
   * {@link #UNLIMITED_STATES} by default (the memory budget bounds the search).
   */
  public long maxStates() {
    return maxStates;
  }

  /**
   * The heap in bytes the search may fill (live after garbage collection) before it answers
   * {@link PlanningResult.NoPlanReason#MEMORY_LIMIT}; by default {@value #DEFAULT_MEMORY_SHARE} of the
   * JVM's maximum heap.
   */
  public long maxMemory() {
    return maxMemory;
  }

  /**
   * Whether the embedded planner keeps searching after its first plan until the timeout, as LAMA 2011 does:
   * lazy weighted A* with h_FF and landmark counts restarted with the weights 5, 3, 2, 1 (on a task with
   * action costs after one more greedy search with cost-sensitive heuristics), each pruning the states that
   * cost at least the best plan so far, and each plan found shortened by removing its redundant steps; the
   * best plan is the answer. False by default.
   */
  public boolean anytime() {
    return anytime;
  }

  /** Where an anytime search hands each better plan as it finds it (validated first); by default nowhere. */
  public java.util.function.Consumer<org.pddls.core.plan.Plan> betterPlans() {
    return betterPlans;
  }

  /**
   * The caller's cancellation signal, read from the planning thread as often as the deadline (every few
   * milliseconds of grounding or search): once it says true, the call stops and throws
   * {@link PlanningCancelledException}. By default never.
   */
  public BooleanSupplier cancelled() {
    return cancelled;
  }

  public Builder toBuilder() {
    return new Builder().search(search).weight(weight).timeout(timeout).maxStates(maxStates).maxMemory(maxMemory)
        .anytime(anytime).betterPlans(betterPlans).cancelled(cancelled);
  }

  /** {@code share} of the JVM's maximum heap, in bytes. */
  public static long heapShare(double share) {
    if (!(share > 0 && share <= 1)) {
      throw new IllegalArgumentException("the share of the heap must be in (0, 1], got " + share);
    }
    return (long) (Runtime.getRuntime().maxMemory() * share);
  }

  public static final class Builder {
    private SearchAlgorithm search = DEFAULT_SEARCH;
    private double weight = 2.0;
    private Duration timeout = Duration.ofSeconds(60);
    private long maxStates = UNLIMITED_STATES;
    private boolean anytime;
    private java.util.function.Consumer<org.pddls.core.plan.Plan> betterPlans = plan -> { };
    private BooleanSupplier cancelled = () -> false;

    /** The cancellation signal (may be set from any thread; read often, so it must be cheap). */
    public Builder cancelled(BooleanSupplier cancelled) {
      this.cancelled = Objects.requireNonNull(cancelled, "cancelled");
      return this;
    }

    public Builder anytime(boolean anytime) {
      this.anytime = anytime;
      return this;
    }

    public Builder betterPlans(java.util.function.Consumer<org.pddls.core.plan.Plan> betterPlans) {
      this.betterPlans = java.util.Objects.requireNonNull(betterPlans, "betterPlans");
      return this;
    }
    private long maxMemory = heapShare(DEFAULT_MEMORY_SHARE);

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

    public Builder maxMemory(long bytes) {
      if (bytes < 1) {
        throw new IllegalArgumentException("maxMemory must be positive, got " + bytes);
      }
      this.maxMemory = bytes;
      return this;
    }

    public PlannerSettings build() {
      return new PlannerSettings(this);
    }
  }
}
