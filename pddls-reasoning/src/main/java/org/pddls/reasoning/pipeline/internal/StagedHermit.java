package org.pddls.reasoning.pipeline.internal;

import java.util.List;
import org.apache.jena.graph.Graph;
import org.pddls.reasoning.owl.OwlInferences;

/**
 * HermiT for OWL → CP → OWL focused on a problem: the first step materializes every individual and property (a
 * conditional predicate may need any inferred fact, e.g. section shapes from {@code owl:hasValue}); the later
 * steps, after the rules, only what the output can hold — inferences about the problem's individuals for the
 * bound binary predicates. At the scaled pegs and holes (N = 1000, 177,665 established facts) this spares
 * asking every individual about every object property again. A rule of a later fixpoint round sees the
 * restricted inferences only. The established facts themselves reach HermiT only when the ontology says
 * something about their property (super-properties, inverses, domains, ranges, chains, ...): otherwise they
 * cannot entail anything, and the second step skips them (the 177,665 {@code insertable} facts at N = 1000;
 * see {@code owl.internal.InertFacts}). One per resolution (it counts its calls).
 */
public final class StagedHermit implements Materializer {

  private final OwlInferences owl;
  private final List<String> individuals;
  private final List<String> properties;
  private int calls;

  public StagedHermit(OwlInferences owl, java.util.Collection<String> individuals, java.util.Collection<String> properties) {
    this.owl = owl;
    this.individuals = List.copyOf(individuals);
    this.properties = List.copyOf(properties);
  }

  @Override
  public Graph infer(Graph data) {
    return calls++ == 0 ? owl.materialize(data) : owl.materialize(data, individuals, properties);
  }

  /** After the rules: HermiT's restricted answer is within its first, full one unless the rules' facts matter. */
  @Override
  public boolean mayInferMore(Graph data, java.util.Collection<org.apache.jena.graph.Triple> added) {
    return !owl.inert(data, added);
  }

  @Override
  public String name() {
    return Materializers.HERMIT;
  }
}
