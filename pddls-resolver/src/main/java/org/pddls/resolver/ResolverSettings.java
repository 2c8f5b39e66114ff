package org.pddls.resolver;

import java.util.Objects;
import org.pddls.jena.context.ContextSettings;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.pddls.reasoning.pipeline.PipelineSettings;

/**
 * How a {@link Resolver} works. Defaults: objects the knowledge knows but the problem lacks are not imported;
 * {@link ReasonerSettings#DEFAULT}, {@link PipelineSettings#DEFAULT}, {@link ContextSettings#DEFAULT} (no
 * remote contexts).
 *
 * @param importObjects add to {@code :objects} the individuals of a bound type that the knowledge knows and
 *     the problem does not list ({@code pddls resolve --import-objects})
 * @param reasoner HermiT's settings (timeout, strategies)
 * @param pipeline OWL → CP → OWL settings (rounds, rule bounds)
 * @param contexts how {@code :context} references are loaded
 */
public record ResolverSettings(
    boolean importObjects, ReasonerSettings reasoner, PipelineSettings pipeline, ContextSettings contexts) {

  public static final ResolverSettings DEFAULT = builder().build();

  public ResolverSettings {
    Objects.requireNonNull(reasoner, "reasoner");
    Objects.requireNonNull(pipeline, "pipeline");
    Objects.requireNonNull(contexts, "contexts");
  }

  public static Builder builder() {
    return new Builder();
  }

  public Builder toBuilder() {
    return new Builder().importObjects(importObjects).reasoner(reasoner).pipeline(pipeline).contexts(contexts);
  }

  public static final class Builder {
    private boolean importObjects;
    private ReasonerSettings reasoner = ReasonerSettings.DEFAULT;
    private PipelineSettings pipeline = PipelineSettings.DEFAULT;
    private ContextSettings contexts = ContextSettings.DEFAULT;

    private Builder() {}

    public Builder importObjects(boolean value) {
      this.importObjects = value;
      return this;
    }

    public Builder reasoner(ReasonerSettings value) {
      this.reasoner = value;
      return this;
    }

    public Builder pipeline(PipelineSettings value) {
      this.pipeline = value;
      return this;
    }

    public Builder contexts(ContextSettings value) {
      this.contexts = value;
      return this;
    }

    public ResolverSettings build() {
      return new ResolverSettings(importObjects, reasoner, pipeline, contexts);
    }
  }
}
