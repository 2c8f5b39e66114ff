package org.pddls.reasoning;

import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphMemFactory;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.pddls.core.diag.Diagnostic;
import org.pddls.reasoning.cp.EstablishedFact;
import org.pddls.reasoning.owl.Entailment;
import org.pddls.reasoning.owl.OwlInferences;
import org.pddls.reasoning.pipeline.Provenance;
import org.pddls.reasoning.pipeline.internal.PipelineResult;

/**
 * What one {@link KnowledgeReasoner#reason} run gives: the knowledge, the request's assertions, every
 * inferred and established triple, each with its {@link Provenance}, and the established facts of every
 * arity. Read-only. {@link #entailment} asks the OWL reasoner about a triple the run did not materialize.
 */
public final class ReasoningResult {

  private final PipelineResult result;
  private final Graph knowledge;
  private final OwlInferences owl;
  private Graph beyondKnowledge;

  ReasoningResult(PipelineResult result, Graph knowledge, OwlInferences owl) {
    this.result = result;
    this.knowledge = knowledge;
    this.owl = owl;
  }

  /** Everything the run holds, read-only: asserted, inferred and established. */
  public Graph graph() {
    return result.graph();
  }

  /** The triples beyond the asserted ones, in the order they were added. */
  public Set<Triple> added() {
    return result.added();
  }

  public Optional<Provenance> provenanceOf(Triple triple) {
    return result.provenanceOf(triple);
  }

  public Map<Triple, Provenance> provenance() {
    return result.provenance();
  }

  /** The facts the conditional predicates established, of every arity. */
  public List<EstablishedFact> facts() {
    return result.facts();
  }

  /** The established fact of {@code predicate} with these arguments, if a rule established it. */
  public Optional<EstablishedFact> established(String predicate, List<Node> arguments) {
    return result.facts().stream()
        .filter(f -> f.predicate().equals(predicate) && f.arguments().equals(arguments))
        .findFirst();
  }

  public int rounds() {
    return result.rounds();
  }

  public boolean fixpoint() {
    return result.fixpoint();
  }

  public List<Diagnostic> warnings() {
    return result.warnings();
  }

  /**
   * Whether {@code triple} or its negation follows from the knowledge plus everything this run added,
   * asked of the OWL reasoner directly (for what the run's focus left out).
   */
  public Entailment entailment(Triple triple) {
    if (beyondKnowledge == null) {
      Graph g = GraphMemFactory.createGraphMem2Basic();
      result.graph().find().forEachRemaining(t -> {
        if (!knowledge.contains(t)) {
          g.add(t);
        }
      });
      beyondKnowledge = g;
    }
    return owl.entailment(beyondKnowledge, triple);
  }
}
