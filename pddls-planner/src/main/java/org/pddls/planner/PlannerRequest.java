package org.pddls.planner;

import java.nio.file.Path;
import java.time.Duration;
import java.util.Objects;
import java.util.Optional;

/**
 * What a front end asks of a planner, whichever it is: the limits and the choices of
 * {@link PlannerOption}. Immutable; built by {@link #builder()}, defaults: 60 s, not optimal, the
 * planner's own program and search, weight 2, no state limit, 75% of the heap.
 *
 * @param timeout the wall-clock limit of one planning call (grounding included)
 * @param optimal whether plans must be optimal (cost)
 * @param path the planner's program, when given ({@link PlannerOption#PATH})
 * @param command the command template, when given ({@link PlannerOption#COMMAND})
 * @param search the embedded search, when given ({@link PlannerOption#SEARCH}); else greedy, or A*
 *     when optimal
 * @param weight the weight of weighted A*
 * @param maxStates the most states the embedded search stores
 * @param maxMemory the heap in bytes the embedded search may fill
 * @param anytime whether the embedded search improves its first plan until the timeout
 * @param betterPlans where the embedded anytime search hands each better plan, validated
 * @param cancelled the caller's cancellation signal: the embedded planner reads it as often as its deadline
 *     and throws {@link PlanningCancelledException}; an external planner's process tree is killed when the
 *     planning thread is interrupted
 */
public record PlannerRequest(Duration timeout, boolean optimal, Optional<Path> path, Optional<String> command,
    Optional<SearchAlgorithm> search, double weight, long maxStates, long maxMemory,
    boolean anytime, java.util.function.Consumer<org.pddls.core.plan.Plan> betterPlans,
    java.util.function.BooleanSupplier cancelled) {

  public PlannerRequest {
    Objects.requireNonNull(timeout, "timeout");
    Objects.requireNonNull(path, "path");
    Objects.requireNonNull(command, "command");
    Objects.requireNonNull(search, "search");
    Objects.requireNonNull(betterPlans, "betterPlans");
    Objects.requireNonNull(cancelled, "cancelled");
  }

  public static Builder builder() {
    return new Builder();
  }

  /** Builds a {@link PlannerRequest}. Not thread-safe. */
  public static final class Builder {
    private Duration timeout = PlannerSettings.DEFAULT.timeout();
    private boolean optimal;
    private Path path;
    private String command;
    private SearchAlgorithm search;
    private double weight = PlannerSettings.DEFAULT.weight();
    private long maxStates = PlannerSettings.DEFAULT.maxStates();
    private long maxMemory = PlannerSettings.DEFAULT.maxMemory();
    private boolean anytime;
    private java.util.function.Consumer<org.pddls.core.plan.Plan> betterPlans = PlannerSettings.DEFAULT.betterPlans();
    private java.util.function.BooleanSupplier cancelled = PlannerSettings.DEFAULT.cancelled();

    private Builder() {}

    public Builder timeout(Duration timeout) {
      this.timeout = Objects.requireNonNull(timeout, "timeout");
      return this;
    }

    public Builder optimal(boolean optimal) {
      this.optimal = optimal;
      return this;
    }

    /** The planner's program; null for its own lookup. */
    public Builder path(Path path) {
      this.path = path;
      return this;
    }

    /** The command template; null for none. */
    public Builder command(String command) {
      this.command = command;
      return this;
    }

    /** The embedded search; null for the default. */
    public Builder search(SearchAlgorithm search) {
      this.search = search;
      return this;
    }

    public Builder weight(double weight) {
      this.weight = weight;
      return this;
    }

    public Builder maxStates(long maxStates) {
      this.maxStates = maxStates;
      return this;
    }

    public Builder maxMemory(long maxMemory) {
      this.maxMemory = maxMemory;
      return this;
    }

    public Builder anytime(boolean anytime) {
      this.anytime = anytime;
      return this;
    }

    public Builder betterPlans(java.util.function.Consumer<org.pddls.core.plan.Plan> betterPlans) {
      this.betterPlans = betterPlans;
      return this;
    }

    /** The cancellation signal; by default never. */
    public Builder cancelled(java.util.function.BooleanSupplier cancelled) {
      this.cancelled = Objects.requireNonNull(cancelled, "cancelled");
      return this;
    }

    public PlannerRequest build() {
      return new PlannerRequest(timeout, optimal, Optional.ofNullable(path), Optional.ofNullable(command),
          Optional.ofNullable(search), weight, maxStates, maxMemory, anytime, betterPlans, cancelled);
    }
  }
}
