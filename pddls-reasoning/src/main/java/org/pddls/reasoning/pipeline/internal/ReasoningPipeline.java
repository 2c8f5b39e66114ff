package org.pddls.reasoning.pipeline.internal;

import org.pddls.reasoning.pipeline.PipelineSettings;
import org.pddls.reasoning.pipeline.Provenance;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Objects;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.cp.PredicateSignature;
import org.pddls.reasoning.kb.KnowledgeBase;

/**
 * The paper's {@code ·^I_OWL+CP = ((·^I_OWL)^I_CP)^I_OWL}: materialize OWL inferences of the asserted
 * knowledge, evaluate every conditional predicate over asserted + inferred triples, add the established
 * assertions, and reason again so that they propagate (super-properties, inverses, domains and ranges, class
 * membership).
 *
 * <p>With {@link PipelineSettings#untilFixpoint()} CP and OWL alternate until a CP round establishes nothing
 * new, at most {@link PipelineSettings#maxRounds()} rounds. Rules that create no new nodes (every SELECT,
 * ASK, and CONSTRUCT or SHACL-AF rule whose triples only relate existing individuals) terminate: each round
 * adds facts over a fixed, finite set of nodes, so only finitely many rounds can add anything; a rule that
 * mints nodes (blank nodes in a CONSTRUCT template, {@code BNODE()}, {@code IRI(CONCAT(...))}) may not, and
 * is stopped by the bound with a warning.
 *
 * <p>Every triple of the result has a {@link Provenance}. Thread-safe; a run does not change its sources.
 */
public final class ReasoningPipeline {

  private final Materializer materializer;
  private final PipelineSettings settings;

  private ReasoningPipeline(Materializer materializer, PipelineSettings settings) {
    this.materializer = Objects.requireNonNull(materializer, "materializer");
    this.settings = Objects.requireNonNull(settings, "settings");
  }

  public static ReasoningPipeline create(Materializer materializer, PipelineSettings settings) {
    return new ReasoningPipeline(materializer, settings);
  }

  public static ReasoningPipeline create(Materializer materializer) {
    return create(materializer, PipelineSettings.DEFAULT);
  }

  /**
   * Runs the pipeline over the union of {@code sources}; rules and shapes are read from the knowledge.
   *
   * @param signatures arity and candidates of the conditional predicates (see {@link PredicateSignature})
   * @throws org.pddls.reasoning.cp.CpException when a rule had an error (after trying every rule)
   */
  public PipelineResult run(
      List<AssertedGraph> sources, Collection<PredicateSignature> signatures, ErrorHandler handler) {
    return new PipelineRun(materializer, settings, handler).run(sources, signatures);
  }

  /**
   * Runs the pipeline over a knowledge base and more asserted graphs (a problem's facts): the knowledge
   * base's documents are sources of their own ({@link AssertedGraph#of(KnowledgeBase)}), so the
   * provenance of an asserted triple names the files that assert it, as {@link KnowledgeBase#sourcesOf}.
   * With {@link Materializers#hermit}, pass the knowledge base HermiT was prepared with.
   */
  public PipelineResult run(KnowledgeBase kb, List<AssertedGraph> more,
      Collection<PredicateSignature> signatures, ErrorHandler handler) {
    List<AssertedGraph> all = new ArrayList<>(AssertedGraph.of(kb));
    all.addAll(more);
    return run(all, signatures, handler);
  }
}
