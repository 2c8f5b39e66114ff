package org.pddls.reasoning.cp.internal;

import java.util.List;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.graph.compose.MultiUnion;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.ModelFactory;
import org.apache.jena.sparql.graph.GraphReadOnly;
import org.pddls.reasoning.cp.ConditionalRule;
import org.pddls.reasoning.cp.CpSettings;
import org.pddls.reasoning.cp.EstablishedFact;
import org.pddls.reasoning.kb.internal.Graphs;
import org.topbraid.shacl.rules.RuleUtil;

/**
 * Evaluates a shape's SHACL-AF rules ({@code sh:rule}: {@code sh:SPARQLRule}, {@code sh:TripleRule}, in
 * {@code sh:order}, with {@code sh:condition}s) with TopBraid; the inferred triples whose predicate is the
 * rule's predicate are the facts.
 *
 * <p>The rules run over the union of data and inferences, so a later rule sees what an earlier one inferred.
 * TopBraid builds that union itself when given no inferences model, but then stores the inferences in Jena's
 * default graph (GraphMem2Fast), whose triple sets collapse on the poorly spread hash codes of triples
 * between sequentially numbered IRIs (as the scaled pegs and holes' are). So the union is built
 * here, the way TopBraid builds it, around an inferences graph of our own ({@code Graphs}). The data graph is
 * wrapped read-only: nothing is written to it.
 */
final class ShaclRuleRunner {

  private ShaclRuleRunner() {}

  static List<EstablishedFact> run(
      ConditionalRule rule, Node shape, Graph closure, Graph data, CpSettings settings, StageDiagnostics reporter) {
    Model shapesModel = ModelFactory.createModelForGraph(closure);
    Graph readOnly = new GraphReadOnly(data);
    Model inferencesModel = ModelFactory.createModelForGraph(Graphs.newGraph());
    inferencesModel.setNsPrefixes(readOnly.getPrefixMapping());
    inferencesModel.withDefaultMappings(shapesModel);
    DeadlineMonitor monitor = new DeadlineMonitor(settings.ruleTimeout());
    Model dataModel = ModelFactory.createModelForGraph(
        new DeadlineGraph(new MultiUnion(new Graph[] {readOnly, inferencesModel.getGraph()}), monitor));
    Model inferred;
    try {
      RuleUtil.executeRules(dataModel, shapesModel, inferencesModel, monitor);
      inferred = inferencesModel;
    } catch (RuntimeException e) {
      if (monitor.expired()) {
        timeout(rule, monitor, reporter);
      } else {
        reporter.error(Codes.SHACL_FAILED,
            rule.describe() + ": the SHACL rule engine failed: " + SparqlCheck.firstLine(e.getMessage()), "");
      }
      return List.of();
    }
    if (monitor.expired()) {
      timeout(rule, monitor, reporter);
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

  static void timeout(ConditionalRule rule, DeadlineMonitor monitor, StageDiagnostics reporter) {
    reporter.error(Codes.TIMEOUT,
        rule.describe() + " timed out after " + monitor.timeout().toMillis() + " ms: nothing established",
        "raise the timeout or simplify the shape");
  }
}
