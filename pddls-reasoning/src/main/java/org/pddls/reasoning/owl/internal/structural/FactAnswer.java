package org.pddls.reasoning.owl.internal.structural;

import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.pddls.reasoning.owl.Entailment;

/**
 * One entailment question answered in the fragment as HermiT answers it (see {@code owl.internal.FactAxioms}):
 * {@code a rdf:type C} and {@code a p b} (p an object property) are entailed iff they are in the closure, and
 * contradicted iff the closure with them added meets an inconsistency (the knowledge entails their negation);
 * C = owl:Thing is entailed, owl:Nothing contradicted. For an annotation or data property, or an unknown one,
 * neither. Null for what the fragment does not decide (built-in classes and predicates, a hypothesis that
 * equates two individuals): HermiT answers those.
 */
final class FactAnswer {

  private FactAnswer() {}

  /**
   * @param asserted the knowledge's triples, {@code extra} the call's (may be null): a fact of a property no
   *     rule reads is entailed iff asserted, the closure does not hold it
   */
  static Entailment of(Signature sig, Facts facts, Triple fact, Graph asserted, Graph extra, Runnable clock) {
    Node a = fact.getSubject();
    Node p = fact.getPredicate();
    Node o = fact.getObject();
    if (p.equals(Vocabulary.TYPE)) {
      if (o.equals(Vocabulary.THING)) {
        return Entailment.ENTAILED;
      }
      if (o.equals(Vocabulary.NOTHING)) {
        return Entailment.CONTRADICTED;
      }
      if (Vocabulary.builtIn(o)) {
        return null;
      }
      if (facts.hasType(a, o)) {
        return Entailment.ENTAILED;
      }
      Closure hypothesis = new Closure(sig.rules, new Facts(facts), clock);
      hypothesis.type(a, o);
      return test(hypothesis);
    }
    if (Vocabulary.builtIn(p) || Vocabulary.builtIn(a) || Vocabulary.builtIn(o)) {
      return null;
    }
    if (!sig.is(p, Kind.OBJECT_PROPERTY)) {
      return Entailment.NOT_ENTAILED;
    }
    if (facts.hasEdge(p, a, o) || asserted.contains(fact) || (extra != null && extra.contains(fact))) {
      return Entailment.ENTAILED;
    }
    Closure hypothesis = new Closure(sig.rules, new Facts(facts), clock);
    hypothesis.edge(p, a, o);
    return test(hypothesis);
  }

  private static Entailment test(Closure hypothesis) {
    try {
      hypothesis.run();
      return Entailment.NOT_ENTAILED;
    } catch (Beyond b) {
      return b.inconsistent ? Entailment.CONTRADICTED : null;
    }
  }
}
