package org.pddls.reasoning.owl.internal.structural;

import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.pddls.reasoning.owl.Entailment;

/**
 * One entailment question answered in the fragment as HermiT answers it (see {@code owl.internal.FactAxioms}):
 * {@code a rdf:type C} is entailed iff C is owl:Thing or reachable from an asserted class of a, contradicted
 * iff C is owl:Nothing; {@code a p b} is entailed iff p is an object property and the triple is asserted, and
 * never contradicted (nothing is inconsistent, and no negative assertion is in the fragment); for an
 * annotation or data property, or an unknown one, neither. Null for what the fragment does not decide
 * (built-in classes and predicates): HermiT answers those.
 */
final class FactAnswer {

  private FactAnswer() {}

  static Entailment of(Signature sig, ClassClosure closure, Triple fact, Graph asserted, Graph extra) {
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
      for (Node c : sig.types.getOrDefault(a, java.util.Set.of())) {
        if (closure.reachable(c).contains(o)) {
          return Entailment.ENTAILED;
        }
      }
      return Entailment.NOT_ENTAILED;
    }
    if (Vocabulary.builtIn(p) || Vocabulary.builtIn(a) || Vocabulary.builtIn(o)) {
      return null;
    }
    if (!sig.is(p, Kind.OBJECT_PROPERTY)) {
      return Entailment.NOT_ENTAILED;
    }
    return asserted.contains(fact) || (extra != null && extra.contains(fact))
        ? Entailment.ENTAILED : Entailment.NOT_ENTAILED;
  }
}
