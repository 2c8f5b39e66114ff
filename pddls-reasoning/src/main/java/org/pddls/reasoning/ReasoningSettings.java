package org.pddls.reasoning;

import java.util.Objects;
import org.pddls.core.diag.Deadline;
import org.pddls.reasoning.cp.CpSettings;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.pddls.reasoning.pipeline.PipelineSettings;

/**
 * How a {@link KnowledgeReasoner} reasons. Defaults: {@link ReasonerSettings#DEFAULT}, {@link
 * PipelineSettings#DEFAULT}.
 *
 * @param owl the OWL reasoner's settings (per-task timeout, what is materialized, the profile check)
 * @param pipeline OWL → CP → OWL: rounds and the rules' bounds ({@link CpSettings})
 */
public record ReasoningSettings(ReasonerSettings owl, PipelineSettings pipeline) {

  public static final ReasoningSettings DEFAULT = builder().build();

  public ReasoningSettings {
    Objects.requireNonNull(owl, "owl");
    Objects.requireNonNull(pipeline, "pipeline");
  }

  public static Builder builder() {
    return new Builder();
  }

  public Builder toBuilder() {
    return new Builder().owl(owl).pipeline(pipeline);
  }

  /** Builds {@link ReasoningSettings}; not thread-safe. */
  public static final class Builder {
    private ReasonerSettings owl = ReasonerSettings.DEFAULT;
    private PipelineSettings pipeline = PipelineSettings.DEFAULT;

    private Builder() {}

    public Builder owl(ReasonerSettings value) {
      this.owl = value;
      return this;
    }

    public Builder pipeline(PipelineSettings value) {
      this.pipeline = value;
      return this;
    }

    /**
     * The same per-task timeout for OWL reasoning tasks and rules, and the run's overall deadline for both
     * (each task gets the smaller of the timeout and what is left).
     */
    public Builder bounds(java.time.Duration taskTimeout, Deadline deadline) {
      this.owl = owl.toBuilder().timeout(taskTimeout).deadline(deadline).build();
      this.pipeline = PipelineSettings.builder().untilFixpoint(pipeline.untilFixpoint()).maxRounds(pipeline.maxRounds())
          .cp(pipeline.cp().toBuilder().timeout(taskTimeout).deadline(deadline).build()).build();
      return this;
    }

    public ReasoningSettings build() {
      return new ReasoningSettings(owl, pipeline);
    }
  }
}
