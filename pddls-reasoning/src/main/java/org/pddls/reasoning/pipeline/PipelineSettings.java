package org.pddls.reasoning.pipeline;

import java.util.Objects;
import org.pddls.reasoning.cp.CpSettings;

/**
 * How the OWL → CP → OWL pipeline runs. Immutable; build with {@link #builder()}.
 *
 * @param untilFixpoint false (the default) for the paper's equation {@code ((·^I_OWL)^I_CP)^I_OWL}: one CP
 *     round between two OWL materializations; true to repeat CP and OWL until CP establishes nothing new
 * @param maxRounds the most CP rounds when iterating; reaching it without a fixpoint is a warning
 * @param cp bounds of the conditional-predicate rules
 */
public record PipelineSettings(boolean untilFixpoint, int maxRounds, CpSettings cp) {

  public static final PipelineSettings DEFAULT = builder().build();

  public PipelineSettings {
    if (maxRounds < 1) {
      throw new IllegalArgumentException("maxRounds must be at least 1: " + maxRounds);
    }
    Objects.requireNonNull(cp, "cp");
  }

  public static Builder builder() {
    return new Builder();
  }

  /** Builds {@link PipelineSettings}; not thread-safe. */
  public static final class Builder {
    private boolean untilFixpoint;
    private int maxRounds = 10;
    private CpSettings cp = CpSettings.DEFAULT;

    private Builder() {}

    public Builder untilFixpoint(boolean value) {
      this.untilFixpoint = value;
      return this;
    }

    public Builder maxRounds(int value) {
      this.maxRounds = value;
      return this;
    }

    public Builder cp(CpSettings value) {
      this.cp = value;
      return this;
    }

    public PipelineSettings build() {
      return new PipelineSettings(untilFixpoint, maxRounds, cp);
    }
  }
}
