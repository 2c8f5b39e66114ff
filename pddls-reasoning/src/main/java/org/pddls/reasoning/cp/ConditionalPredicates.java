package org.pddls.reasoning.cp;

import java.util.Collection;
import java.util.List;
import java.util.Objects;
import org.apache.jena.graph.Graph;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.cp.internal.StageDiagnostics;
import org.pddls.reasoning.cp.internal.RuleDiscovery;
import org.pddls.reasoning.cp.internal.RuleEvaluation;

/**
 * Role construction, the paper's {@code Establish(R, q) = {R(a,b) | (a,b) in [[q]]Δ}}: finds the rules of
 * conditional predicates ({@code p pddls:establishedWith rule}) in a graph and evaluates them over a graph.
 *
 * <p>Rules are SPARQL literals ({@code "..."@sparql} or {@code "..."^^pddls:sparql}: SELECT with one
 * variable per argument in argument order, ASK for a 0-ary predicate, CONSTRUCT of {@code a p b} triples)
 * run by Jena ARQ, or SHACL shape IRIs run by TopBraid SHACL: a shape with SHACL-AF {@code sh:rule}s gives
 * the triples with predicate {@code p} it infers; a shape without rules is a pair shape that each candidate
 * argument tuple (reified as a {@code pddl:parameters} node with {@code pddl:param1..n}) must conform to.
 *
 * <p>Only read-only queries run, without SERVICE or script functions, each bounded in time and result size
 * (see {@link CpSettings}). The data graph is never changed. Thread-safe: no state beyond the settings.
 */
public final class ConditionalPredicates {

  private final CpSettings settings;

  private ConditionalPredicates(CpSettings settings) {
    this.settings = Objects.requireNonNull(settings, "settings");
  }

  public static ConditionalPredicates create(CpSettings settings) {
    return new ConditionalPredicates(settings);
  }

  public static ConditionalPredicates create() {
    return create(CpSettings.DEFAULT);
  }

  public CpSettings settings() {
    return settings;
  }

  /**
   * The rules stated in {@code graph}, sorted by predicate, form and body. A shape IRI that names no shape
   * is reported as a warning (with the closest shape name, if one is close) and left out; so is an object
   * that is neither a tagged or typed SPARQL literal nor a resource.
   */
  public List<ConditionalRule> discover(Graph graph, ErrorHandler handler) {
    return RuleDiscovery.discover(graph, handler);
  }

  /**
   * Discovers the rules in {@code data} and evaluates them over {@code data} (the caller passes asserted +
   * OWL-inferred triples as one graph; rules and shapes are read from it too).
   *
   * @param signatures what is known of the predicates (arity, candidates); a rule's predicate without a
   *     signature is evaluated with unknown arity
   * @throws CpException after evaluating every rule, when any rule had an error
   */
  public CpResult evaluate(Graph data, Collection<PredicateSignature> signatures, ErrorHandler handler) {
    StageDiagnostics reporter = new StageDiagnostics(handler);
    return evaluate(data, discover(data, reporter), signatures, reporter);
  }

  /**
   * As {@link #evaluate(Graph, Collection, ErrorHandler)}, with each rule's diagnostics placed where the rule
   * is written.
   */
  public CpResult evaluate(Graph data, Collection<PredicateSignature> signatures, ErrorHandler handler,
      RuleSites sites) {
    StageDiagnostics reporter = new StageDiagnostics(handler);
    return new RuleEvaluation(settings, data, signatures, reporter, sites)
        .run(RuleDiscovery.discover(data, reporter, sites));
  }

  /** Evaluates the given rules over {@code data} (shapes are read from {@code data}). */
  public CpResult evaluate(
      Graph data,
      List<ConditionalRule> rules,
      Collection<PredicateSignature> signatures,
      ErrorHandler handler) {
    return new RuleEvaluation(settings, data, signatures, handler).run(rules);
  }
}
