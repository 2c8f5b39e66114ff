package org.pddls.reasoning.cp.internal;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphMemFactory;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.graph.compose.MultiUnion;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.ModelFactory;
import org.apache.jena.rdf.model.RDFNode;
import org.apache.jena.sparql.graph.GraphReadOnly;
import org.apache.jena.vocabulary.RDF;
import org.pddls.reasoning.cp.ConditionalRule;
import org.pddls.reasoning.cp.CpSettings;
import org.pddls.reasoning.cp.EstablishedFact;
import org.pddls.reasoning.cp.PredicateSignature;
import org.topbraid.shacl.validation.ValidationEngine;
import org.topbraid.shacl.validation.ValidationEngineConfiguration;
import org.topbraid.shacl.validation.ValidationResult;
import org.topbraid.shacl.validation.ValidationUtil;

/**
 * IBM's pair-shape style: each candidate argument tuple is reified as a node {@code _:t a
 * pddl:parameters; pddl:param1 a1; pddl:param2 a2 ...} and validated against the shape with TopBraid; the
 * fact holds when the node conforms.
 *
 * <p>Cost: one focus-node validation per tuple, the product of the candidate counts (N x M for a binary
 * predicate), each running every constraint of the shape; that is why candidates are only the individuals
 * whose types fit the parameter types, and why the product is capped ({@link CpSettings#maxPairCandidates}).
 * Tuples are validated in batches so that the reified nodes of one batch only are in memory.
 */
final class PairShapeRunner {

  private static final int BATCH = 20_000;

  private PairShapeRunner() {}

  static List<EstablishedFact> run(
      ConditionalRule rule,
      PredicateSignature signature,
      Node shape,
      Graph closure,
      Graph data,
      CpSettings settings,
      StageDiagnostics reporter) {
    if (!signature.hasCandidates()) {
      reporter.warning(Codes.NO_CANDIDATES,
          rule.describe() + " is a pair shape, but no candidate individuals were given: it establishes nothing",
          "pass the candidates per argument position in the PredicateSignature");
      return List.of();
    }
    List<List<Node>> candidates = signature.candidates();
    long total = 1;
    for (List<Node> position : candidates) {
      total = Math.multiplyExact(total, (long) position.size());
    }
    if (total > settings.maxPairCandidates()) {
      reporter.error(Codes.RESULT_CAP,
          rule.describe() + " would validate " + total + " argument tuples, more than the cap "
              + settings.maxPairCandidates() + ": nothing established",
          "narrow the candidates (type the predicate's parameters), or write the rule in SPARQL");
      return List.of();
    }
    List<Node> params = new ArrayList<>();
    for (int i = 1; i <= candidates.size(); i++) {
      params.add(NodeFactory.createURI(settings.paramPrefix() + i));
    }
    Node parametersClass = NodeFactory.createURI(settings.parametersClass());
    Model shapesModel = ModelFactory.createModelForGraph(closure);
    DeadlineMonitor monitor = new DeadlineMonitor(settings.ruleTimeout());
    Graph watched = new DeadlineGraph(data, monitor);
    FactSink sink = new FactSink(rule, settings.maxResults(), reporter);
    TupleIterator tuples = new TupleIterator(candidates);
    try {
      while (tuples.hasNext()) {
        Graph batch = GraphMemFactory.createGraphMem2Basic();
        List<Node> focus = new ArrayList<>();
        List<List<Node>> batchTuples = new ArrayList<>();
        while (tuples.hasNext() && focus.size() < BATCH) {
          List<Node> tuple = tuples.next();
          Node t = NodeFactory.createBlankNode();
          batch.add(Triple.create(t, RDF.type.asNode(), parametersClass));
          for (int i = 0; i < tuple.size(); i++) {
            batch.add(Triple.create(t, params.get(i), tuple.get(i)));
          }
          focus.add(t);
          batchTuples.add(tuple);
        }
        Set<Node> failed = validate(batch, watched, shapesModel, shape, focus, monitor);
        if (monitor.isCanceled()) {
          ShaclRuleRunner.timeout(rule, monitor, reporter);
          return List.of();
        }
        for (int i = 0; i < focus.size(); i++) {
          if (!failed.contains(focus.get(i))) {
            sink.count();
            sink.add(batchTuples.get(i));
          }
        }
      }
    } catch (FactSink.CapExceeded e) {
      sink.capError();
      return List.of();
    } catch (RuntimeException e) {
      if (monitor.expired()) {
        ShaclRuleRunner.timeout(rule, monitor, reporter);
      } else {
        reporter.error(Codes.SHACL_FAILED,
            rule.describe() + ": SHACL validation failed: " + SparqlCheck.firstLine(e.getMessage()), "");
      }
      return List.of();
    }
    return sink.facts();
  }

  private static Set<Node> validate(
      Graph batch, Graph data, Model shapesModel, Node shape, List<Node> focus, DeadlineMonitor monitor) {
    MultiUnion union = new MultiUnion(new Graph[] {batch, new GraphReadOnly(data)});
    union.setBaseGraph(batch);
    Model dataModel = ModelFactory.createModelForGraph(union);
    ValidationEngineConfiguration config = new ValidationEngineConfiguration().setReportDetails(false);
    ValidationEngine engine = ValidationUtil.createValidationEngine(dataModel, shapesModel, config);
    engine.setProgressMonitor(monitor);
    List<RDFNode> nodes = new ArrayList<>(focus.size());
    for (Node n : focus) {
      nodes.add(dataModel.asRDFNode(n));
    }
    engine.validateNodesAgainstShape(nodes, shape);
    Set<Node> failed = new HashSet<>();
    for (ValidationResult r : engine.getValidationReport().results()) {
      failed.add(r.getFocusNode().asNode());
    }
    return failed;
  }

  /** The cartesian product of the candidate lists, lazily, in lexical order of positions. */
  private static final class TupleIterator {
    private final List<List<Node>> lists;
    private final int[] index;
    private boolean done;

    TupleIterator(List<List<Node>> lists) {
      this.lists = lists;
      this.index = new int[lists.size()];
      this.done = lists.stream().anyMatch(List::isEmpty);
    }

    boolean hasNext() {
      return !done;
    }

    List<Node> next() {
      List<Node> tuple = new ArrayList<>(lists.size());
      for (int i = 0; i < lists.size(); i++) {
        tuple.add(lists.get(i).get(index[i]));
      }
      int i = lists.size() - 1;
      while (i >= 0 && ++index[i] == lists.get(i).size()) {
        index[i] = 0;
        i--;
      }
      done = i < 0;
      return tuple;
    }
  }
}
