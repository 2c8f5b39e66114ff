package org.pddls.reasoning.cp.internal;

import java.util.ArrayList;
import java.util.Collection;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.cp.ConditionalRule;
import org.pddls.reasoning.cp.CpException;
import org.pddls.reasoning.cp.CpResult;
import org.pddls.reasoning.cp.CpSettings;
import org.pddls.reasoning.cp.EstablishedFact;
import org.pddls.reasoning.cp.PredicateSignature;
import org.pddls.reasoning.cp.RuleForm;
import org.pddls.reasoning.cp.RuleSites;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/** One evaluation pass over a data graph: every rule is tried, then errors (if any) are thrown together. */
public final class RuleEvaluation {

  private static final Logger LOG = LoggerFactory.getLogger(RuleEvaluation.class);

  private final CpSettings settings;
  private final Graph data;
  private final Map<String, PredicateSignature> signatures = new LinkedHashMap<>();
  private final StageDiagnostics reporter;
  /** Whether the last rule evaluated gave distinct facts (known for SELECT DISTINCT rules). */
  private boolean distinct;

  private final RuleSites sites;

  public RuleEvaluation(
      CpSettings settings, Graph data, Collection<PredicateSignature> signatures, ErrorHandler handler) {
    this(settings, data, signatures, handler, RuleSites.NONE);
  }

  /** @param sites where the rules are written, for their diagnostics */
  public RuleEvaluation(CpSettings settings, Graph data, Collection<PredicateSignature> signatures,
      ErrorHandler handler, RuleSites sites) {
    this.sites = sites;
    this.settings = settings;
    this.data = data;
    for (PredicateSignature s : signatures) {
      this.signatures.put(s.iri(), s);
    }
    this.reporter = handler instanceof StageDiagnostics r ? r : new StageDiagnostics(handler);
  }

  public CpResult run(List<ConditionalRule> rules) {
    // First-found order without duplicates. The hash set is only built when needed: the facts of a first
    // rule that are distinct already (a SELECT DISTINCT) are taken as they are (177,665 facts at the scaled
    // pegs and holes, N = 1000, where hashing them again was a third of the rule's time).
    List<EstablishedFact> facts = new ArrayList<>();
    Set<EstablishedFact> seen = null;
    Map<String, Long> millis = new LinkedHashMap<>();
    for (ConditionalRule rule : rules) {
      long start = System.nanoTime();
      distinct = false;
      reporter.at(RuleSite.of(sites, rule));
      List<EstablishedFact> found;
      try {
        found = evaluate(rule);
      } finally {
        reporter.at(RuleSite.NONE);
      }
      long ms = (System.nanoTime() - start) / 1_000_000;
      millis.merge(rule.id(), ms, Long::sum);
      LOG.debug("{}: {} facts in {} ms", rule.describe(), found.size(), ms);
      if (facts.isEmpty() && distinct) {
        facts.addAll(found);
        continue;
      }
      if (seen == null) {
        seen = new HashSet<>(facts);
      }
      for (EstablishedFact f : found) {
        if (seen.add(f)) {
          facts.add(f);
        }
      }
    }
    if (reporter.hasErrors()) {
      throw new CpException(reporter.diagnostics());
    }
    return new CpResult(List.copyOf(facts), rules, millis, reporter.warnings());
  }

  private List<EstablishedFact> evaluate(ConditionalRule rule) {
    PredicateSignature signature =
        signatures.getOrDefault(rule.predicate(), PredicateSignature.unknownArity(rule.predicate()));
    if (rule.form() == RuleForm.SPARQL) {
      SparqlRuleRunner.Facts found = SparqlRuleRunner.run(rule, signature, data, settings, reporter);
      distinct = found.distinct();
      return found.facts();
    }
    Node shape = rule.object();
    Graph closure = ShapeClosure.of(data, shape);
    String service = ShapeClosure.firstServiceQuery(closure);
    if (service != null) {
      reporter.error(Codes.SERVICE_REFUSED,
          rule.describe() + " has a SPARQL query that calls SERVICE: federated queries are refused",
          "rules run over the local knowledge base only");
      return List.of();
    }
    String java = ShapeClosure.firstJavaReference(closure);
    if (java != null) {
      reporter.error(Codes.JAVA_REFUSED,
          rule.describe() + " refers to " + java + ": java: extension functions load classes by name and are"
              + " refused", "use the SPARQL 1.1 built-in functions");
      return List.of();
    }
    if (ShapeClosure.hasRules(closure, shape)) {
      if (signature.hasArity() && signature.arity() != 2) {
        reporter.error(Codes.ARITY,
            rule.describe() + " has SHACL-AF rules, which infer triples (binary facts), but the predicate has "
                + signature.arity() + " arguments", "");
        return List.of();
      }
      return ShaclRuleRunner.run(rule, shape, closure, data, settings, reporter);
    }
    return PairShapeRunner.run(rule, signature, shape, closure, data, settings, reporter);
  }
}
