package org.pddls.reasoning.cp.internal;

import java.util.List;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.ModelFactory;
import org.apache.jena.sparql.graph.GraphReadOnly;
import org.pddls.reasoning.cp.ConditionalRule;
import org.pddls.reasoning.cp.CpSettings;
import org.pddls.reasoning.cp.EstablishedFact;
import org.topbraid.shacl.rules.RuleUtil;

/**
 * Evaluates a shape's SHACL-AF rules ({@code sh:rule}: {@code sh:SPARQLRule}, {@code sh:TripleRule}, in
 * {@code sh:order}, with {@code sh:condition}s) with TopBraid; the inferred triples whose predicate is the
 * rule's predicate are the facts.
 *
 * <p>No inferences model is passed to {@code RuleUtil.executeRules}: TopBraid then makes its own and runs
 * the rules over the union of data and inferences, so a later rule sees what an earlier one inferred (passing
 * our own model would break that chaining). The data graph is wrapped read-only: nothing is written to it.
 */
final class ShaclRuleRunner {

  private ShaclRuleRunner() {}

  static List<EstablishedFact> run(
      ConditionalRule rule, Node shape, Graph closure, Graph data, CpSettings settings, Reporter reporter) {
    Model dataModel = ModelFactory.createModelForGraph(new GraphReadOnly(data));
    Model shapesModel = ModelFactory.createModelForGraph(closure);
    DeadlineMonitor monitor = new DeadlineMonitor(settings.timeout());
    Model inferred;
    try {
      inferred = RuleUtil.executeRules(dataModel, shapesModel, null, monitor);
    } catch (RuntimeException e) {
      if (monitor.expired()) {
        timeout(rule, settings, reporter);
      } else {
        reporter.error(Codes.SHACL_FAILED,
            rule.describe() + ": the SHACL rule engine failed: " + SparqlCheck.firstLine(e.getMessage()), "");
      }
      return List.of();
    }
    if (monitor.expired()) {
      timeout(rule, settings, reporter);
      return List.of();
    }
    FactSink sink = new FactSink(rule, settings.maxResults(), reporter);
    long foreign = 0;
    try {
      for (Triple t : inferred.getGraph().find().toList()) {
        sink.count();
        Node p = t.getPredicate();
        if (p.isURI() && p.getURI().equals(rule.predicate())) {
          sink.add(List.of(t.getSubject(), t.getObject()));
        } else {
          foreign++;
        }
      }
    } catch (FactSink.CapExceeded e) {
      sink.capError();
      return List.of();
    }
    if (foreign > 0) {
      reporter.warning(Codes.FOREIGN_TRIPLES,
          rule.describe() + " inferred " + foreign + " triple" + (foreign == 1 ? "" : "s")
              + " with another predicate: not added",
          "a rule establishes its own predicate only");
    }
    return sink.facts();
  }

  static void timeout(ConditionalRule rule, CpSettings settings, Reporter reporter) {
    reporter.error(Codes.TIMEOUT,
        rule.describe() + " timed out after " + settings.timeout().toMillis() + " ms: nothing established",
        "raise CpSettings.timeout or simplify the shape");
  }
}
