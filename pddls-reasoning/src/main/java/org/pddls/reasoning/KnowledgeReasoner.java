package org.pddls.reasoning;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Objects;
import java.util.Set;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.pddls.core.diag.Deadline;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.jena.context.SymbolKind;
import org.pddls.reasoning.cp.CpVocabulary;
import org.pddls.reasoning.cp.PredicateSignature;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.owl.OwlInferences;
import org.pddls.reasoning.owl.OwlReasoner;
import org.pddls.reasoning.pipeline.internal.AssertedGraph;
import org.pddls.reasoning.pipeline.internal.Materializer;
import org.pddls.reasoning.pipeline.internal.Materializers;
import org.pddls.reasoning.pipeline.internal.PddlKnowledge;
import org.pddls.reasoning.pipeline.internal.PipelineResult;
import org.pddls.reasoning.pipeline.internal.ReasoningPipeline;
import org.pddls.reasoning.pipeline.internal.StagedHermit;

/**
 * Reasoning over knowledge, as PDDLS does it: the knowledge base prepared once by the OWL reasoner (HermiT:
 * classified, realized, kept warm), then any number of {@link #reason} runs of the paper's OWL → conditional
 * predicates → OWL over the knowledge plus what each {@link ReasoningRequest} asserts (a problem's facts).
 * The one entry point of {@code pddls ask}, the resolver and any other user of the pipeline.
 *
 * <pre>{@code
 * KnowledgeReasoner reasoner = KnowledgeReasoner.builder().knowledge(kb).settings(settings).build(handler);
 * ReasoningResult r = reasoner.reason(
 *     ReasoningRequest.builder().problem(domain, problem, names, "problem.pddls").focusOnProblem().build(),
 *     handler);
 * r.provenanceOf(triple);  // asserted in FILE, inferred by OWL (HermiT), established by rule ...
 * }</pre>
 *
 * <p>Each run starts from the knowledge alone: a request's assertions never stay. Not thread-safe (the warm
 * reasoner is one mutable ABox): confine an instance to one thread.
 */
public final class KnowledgeReasoner {

  /** How provenance names the OWL reasoner: {@code inferred by OWL (HermiT)}. */
  public static final String OWL_REASONER = Materializers.HERMIT;

  private final KnowledgeBase knowledge;
  private final OwlInferences owl;
  private final ReasoningSettings settings;
  private final boolean hasRules;

  private KnowledgeReasoner(KnowledgeBase knowledge, OwlInferences owl, ReasoningSettings settings) {
    this.knowledge = knowledge;
    this.owl = owl;
    this.settings = settings;
    this.hasRules = knowledge.graph().contains(
        Node.ANY, NodeFactory.createURI(CpVocabulary.ESTABLISHED_WITH), Node.ANY);
  }

  public static Builder builder() {
    return new Builder();
  }

  public KnowledgeBase knowledge() {
    return knowledge;
  }

  /** The warm OWL reasoner, for questions beyond a run (hierarchies, one entailment). */
  public OwlInferences inferences() {
    return owl;
  }

  public ReasoningSettings settings() {
    return settings;
  }

  /** Whether the knowledge has conditional predicates ({@code pddls:establishedWith}). */
  public boolean hasRules() {
    return hasRules;
  }

  /**
   * OWL → CP → OWL over the knowledge and the request's assertions (repeated to a fixpoint with {@link
   * org.pddls.reasoning.pipeline.PipelineSettings#untilFixpoint()}). Warnings go to {@code handler}.
   *
   * @throws org.pddls.reasoning.cp.CpException when a rule had an error (after trying every rule)
   * @throws org.pddls.reasoning.owl.InconsistentKnowledgeException when the assertions make the knowledge
   *     inconsistent
   * @throws org.pddls.reasoning.owl.ReasoningTimeoutException when a task outlives its timeout or the deadline
   */
  public ReasoningResult reason(ReasoningRequest request, ErrorHandler handler) {
    Objects.requireNonNull(request, "request");
    PddlKnowledge pddl = request.domain() == null
        ? null : PddlKnowledge.of(request.domain(), request.problem(), request.names());
    List<AssertedGraph> more = new ArrayList<>();
    if (pddl != null && request.problem() != null) {
      more.add(new AssertedGraph(request.problemSource(), pddl.facts()));
    }
    request.graphs().forEach((name, graph) -> more.add(new AssertedGraph(name, graph)));
    List<PredicateSignature> signatures = new ArrayList<>(request.signatures());
    if (pddl != null) {
      signatures.addAll(pddl.signatures());
    }
    PipelineResult result = ReasoningPipeline.create(materializer(request, pddl), settings.pipeline())
        .run(knowledge, more, signatures, handler);
    return new ReasoningResult(result, knowledge.graph(), owl);
  }

  /**
   * A conditional predicate may need any inferred fact about any individual (the pegs' section shapes come
   * from {@code owl:hasValue}, about individuals no problem lists): with rules, the first OWL step
   * materializes everything. Without them, only the focus matters, decided pair by pair.
   */
  private Materializer materializer(ReasoningRequest request, PddlKnowledge pddl) {
    Set<String> individuals = request.individuals();
    Set<String> properties = request.properties();
    if (request.focusOnProblem() && pddl != null) {
      individuals = pddl.individuals();
      properties = boundBinaryPredicates(request);
    }
    if (individuals == null && properties == null) {
      return Materializers.hermit(owl);
    }
    if (!hasRules) {
      return Materializers.hermit(owl, individuals, properties);
    }
    return request.narrowAfterRules()
        ? new StagedHermit(owl, individuals == null ? List.of() : individuals, properties == null ? List.of() : properties)
        : Materializers.hermit(owl);
  }

  private static Set<String> boundBinaryPredicates(ReasoningRequest request) {
    Set<String> iris = new LinkedHashSet<>();
    for (PredicateDeclaration p : request.domain().predicates()) {
      if (p.arity() == 2) {
        request.names().iriOf(SymbolKind.PREDICATE, p.name()).ifPresent(iris::add);
      }
    }
    return iris;
  }

  /** Builds a {@link KnowledgeReasoner}; not thread-safe. */
  public static final class Builder {
    private KnowledgeBase knowledge = KnowledgeBase.empty();
    private ReasoningSettings settings = ReasoningSettings.DEFAULT;

    private Builder() {}

    public Builder knowledge(KnowledgeBase value) {
      this.knowledge = Objects.requireNonNull(value, "knowledge");
      return this;
    }

    public Builder settings(ReasoningSettings value) {
      this.settings = Objects.requireNonNull(value, "settings");
      return this;
    }

    /**
     * Prepares the OWL reasoner over the knowledge (the settings' deadline bounds it).
     *
     * @throws org.pddls.reasoning.owl.InconsistentKnowledgeException if the knowledge is inconsistent
     * @throws org.pddls.reasoning.owl.ReasoningTimeoutException if preparing outlives the timeout or deadline
     */
    public KnowledgeReasoner build(ErrorHandler handler) {
      OwlInferences owl = OwlReasoner.create(settings.owl()).prepare(knowledge, handler);
      return new KnowledgeReasoner(knowledge, owl, settings);
    }
  }

  /** The deadline both the OWL steps and the rules honour. */
  public Deadline deadline() {
    return settings.owl().deadline();
  }
}
