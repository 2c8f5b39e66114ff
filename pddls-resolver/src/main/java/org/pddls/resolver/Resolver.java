package org.pddls.resolver;

import java.util.List;
import java.util.Objects;
import org.apache.jena.graph.GraphMemFactory;
import org.pddls.core.diag.CallDeadline;
import org.pddls.core.diag.Deadline;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.jena.context.ContextResolver;
import org.pddls.reasoning.KnowledgeReasoner;
import org.pddls.reasoning.ReasoningSettings;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.owl.OwlInferences;
import org.pddls.resolver.internal.Equivalences;
import org.pddls.resolver.internal.ResolutionRun;

/**
 * The PDDLS resolver: PDDLS domain(s) + problem + knowledge → plain PDDL and a {@link Resolution}.
 *
 * <p>Built once: the knowledge base is bridged to OWL, classified and realized by HermiT, and its
 * equivalences ({@code owl:equivalentClass}, {@code owl:equivalentProperty}, {@code owl:sameAs}, asserted or
 * inferred) are computed; then {@link #resolve} runs per problem, each call starting from the knowledge
 * alone (a problem's facts never stay), so that a control loop re-resolves a changing scene without reloading
 * or reclassifying anything.
 *
 * <p>What {@link #resolve} does, in order:
 * <ol>
 *   <li>names to IRIs through the contexts (the problem sees {@code [domain, problem]});
 *   <li>domains merged: the one the problem's {@code :domain} names first (it gives the output's name),
 *       then the others in the order given; types, constants, predicates, functions and actions bound to the
 *       same or equivalent IRIs get one name — the first met in that order (so the primary domain's name
 *       wins); the same name with other IRIs or another arity is an error at both positions;
 *   <li>the problem's objects ({@code rdf:type} of their bound types) and positive unary and binary init
 *       facts ({@code rdf:type}, property assertion) asserted, then OWL (HermiT) → conditional predicates →
 *       OWL (HermiT);
 *   <li>added to {@code :init}: every fact the result holds for a predicate bound to an IRI, among the
 *       problem's objects and the domain's constants that have IRIs, not already there; after the problem's
 *       own init, sorted by predicate then arguments. Facts of predicates some action adds or deletes are
 *       {@link AddedFact#dynamic()};
 *   <li>objects without a type, or typed {@code object}, get the most specific bound type the knowledge
 *       entails; objects bound to one IRI or proven {@code owl:sameAs} get the first one's name;
 *   <li>with {@link ResolverSettings#importObjects()}, individuals of a bound type that the knowledge knows
 *       and the problem lacks become objects (named after their IRI's local name).
 * </ol>
 *
 * <p>Open world vs closed world: OWL's answers are open-world, the planner's initial state closed-world. A
 * fact the knowledge does not entail is simply not added, and the planner takes it as false; only when the
 * knowledge entails the <em>negation</em> of an init fact (or of an object's type) does the resolver stop,
 * with an error at that fact's position ({@code resolve-contradicted-init}, {@code
 * resolve-contradicted-type}), since no reading makes the problem's state true.
 *
 * <p>Not thread-safe: confine a resolver to one thread (the warm HermiT reasoner is one mutable ABox), or
 * keep one per thread (a {@link ThreadLocal}, or a pool of resolvers built alike). It is reusable for any
 * number of problems; results of successive calls are independent.
 *
 * <p>A control loop builds it once and, per cycle, resolves the current scene with the knowledge perception
 * just produced, for that call only, and a budget ({@link CallContext}); then plans the resolution:
 *
 * <pre>{@code
 * Resolver resolver = Resolver.builder().knowledge(commonSense).build(handler);   // once: HermiT warm
 * Planner planner = EmbeddedPlanner.create();                                      // thread-safe
 * while (running) {
 *   CallContext call = CallContext.builder()
 *       .scene("perception", sceneGraph)              // added for this call only
 *       .timeout(Duration.ofMillis(500)).cancelled(newSceneArrived::get).build();
 *   Resolution r = resolver.resolve(List.of(domain), problemOf(scene), call, handler);
 *   PlanningResult result = planner.plan(r.domain(), r.problem());
 *   // execute result's steps; r.names() gives each action's and object's IRI
 * }
 * }</pre>
 */
public final class Resolver {

  private static final org.slf4j.Logger LOG = org.slf4j.LoggerFactory.getLogger(Resolver.class);

  private final ResolutionRun.PreparedKnowledge warm;

  private Resolver(ResolutionRun.PreparedKnowledge warm) {
    this.warm = warm;
  }

  public static Builder builder() {
    return new Builder();
  }

  public ResolverSettings settings() {
    return warm.settings();
  }

  /** The warm HermiT reasoner (for questions beyond resolution, e.g. the CLI's summary). */
  public OwlInferences inferences() {
    return warm.reasoner().inferences();
  }

  public KnowledgeBase knowledge() {
    return warm.reasoner().knowledge();
  }

  /**
   * Resolves {@code problem} against {@code domains} (one of which the problem's {@code :domain} names) and
   * the knowledge. Warnings (e.g. a rule naming a missing shape) go to {@code handler}.
   *
   * @throws ResolverException for conflicting definitions, an unknown {@code :domain}, contradicted facts
   * @throws org.pddls.core.diag.InputException for bad contexts, inconsistent knowledge, reasoning timeouts
   */
  public Resolution resolve(List<Domain> domains, Problem problem, ErrorHandler handler) {
    return resolve(domains, problem, CallContext.NONE, handler);
  }

  /**
   * Like {@link #resolve(List, Problem, ErrorHandler)}, with the scene knowledge of {@code call} asserted for
   * this call only (it is a source of its own: provenance says "asserted in NAME"), its budget bounding every
   * stage (a running OWL task or rule too) and its cancellation checked between stages.
   *
   * @throws ResolverException also {@code resolve-timeout} or {@code resolve-cancelled}
   */
  public Resolution resolve(List<Domain> domains, Problem problem, CallContext call, ErrorHandler handler) {
    Objects.requireNonNull(domains, "domains");
    Objects.requireNonNull(problem, "problem");
    Objects.requireNonNull(call, "call");
    // The call's timeout bounds every stage, a running OWL task or rule too, not only the steps between them.
    Deadline deadline = call.timeout().map(Deadline::after).orElse(Deadline.NONE);
    return CallDeadline.within(deadline,
        () -> new ResolutionRun(warm, call, handler).run(List.copyOf(domains), problem));
  }

  /** Builds a {@link Resolver}; not thread-safe. */
  public static final class Builder {
    private KnowledgeBase knowledge = KnowledgeBase.empty();
    private ResolverSettings settings = ResolverSettings.DEFAULT;

    private Builder() {}

    public Builder knowledge(KnowledgeBase value) {
      this.knowledge = Objects.requireNonNull(value, "knowledge");
      return this;
    }

    public Builder settings(ResolverSettings value) {
      this.settings = Objects.requireNonNull(value, "settings");
      return this;
    }

    /**
     * Prepares HermiT over the knowledge (classified, realized, kept warm).
     *
     * @throws org.pddls.core.diag.InputException if the knowledge is inconsistent or reasoning times out
     */
    public Resolver build(ErrorHandler handler) {
      long start = System.nanoTime();
      KnowledgeReasoner reasoner = KnowledgeReasoner.builder().knowledge(knowledge)
          .settings(ReasoningSettings.builder().owl(settings.reasoner()).pipeline(settings.pipeline()).build())
          .build(handler);
      OwlInferences owl = reasoner.inferences();
      long prepared = System.nanoTime();
      // The hierarchies only (no individuals asked): the equivalences the merge aligns names by.
      Equivalences tbox = new Equivalences()
          .addAll(knowledge.graph())
          .addAll(owl.infer(GraphMemFactory.createGraphMem2Basic(), List.of(), List.of()));
      LOG.debug("resolver: OWL reasoning prepared in {} ms ({}), hierarchies for the merge in {} ms",
          (prepared - start) / 1_000_000, owl.timings().containsKey("structural") ? "structural closure" : "HermiT",
          (System.nanoTime() - prepared) / 1_000_000);
      return new Resolver(new ResolutionRun.PreparedKnowledge(reasoner, tbox, settings, ContextResolver.create(settings.contexts())));
    }
  }
}
