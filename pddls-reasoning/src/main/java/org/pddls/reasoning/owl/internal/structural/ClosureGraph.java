package org.pddls.reasoning.owl.internal.structural;

import java.util.Collection;
import java.util.LinkedHashSet;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.pddls.reasoning.kb.internal.Graphs;
import org.pddls.reasoning.owl.ReasonerSettings;

/**
 * The inferred triples of a closure, as HermiT's materialization gives them (see {@code owl.internal.Materializer}):
 * per individual asked for, every class it belongs to (owl:Thing left out); the object property assertions
 * between two of them (of the properties asked for); between named classes, {@code rdfs:subClassOf} to every
 * strict superclass and {@code owl:equivalentClass} to every equivalent one, and the same for object
 * properties. No {@code owl:sameAs}: the closure hands equalities to HermiT. Asserted triples are left out.
 */
final class ClosureGraph {

  private ClosureGraph() {}

  /**
   * @param hierarchies null when the settings ask for neither hierarchy
   * @param individualIris the individuals asked for; null: every named individual of {@code sig}
   * @param propertyIris the object properties asked for; null: all
   * @param asserted the knowledge base's triples
   * @param known the caller's triples (may be null), left out too
   */
  static Graph of(Signature sig, Facts facts, Hierarchies hierarchies, ReasonerSettings settings,
      Collection<String> individualIris, Collection<String> propertyIris, Graph asserted, Graph known) {
    Graph out = Graphs.newGraph();
    Set<Node> individuals = individuals(sig, individualIris);
    for (Node a : individuals) {
      for (Node c : facts.types(a)) {
        add(out, Triple.create(a, Vocabulary.TYPE, c), asserted, known);
      }
    }
    Set<Node> properties = sig.all(Kind.OBJECT_PROPERTY);
    if (settings.propertyAssertions()) {
      for (Node p : facts.edgeProperties()) {
        if (properties.contains(p) && (propertyIris == null || propertyIris.contains(p.getURI()))) {
          facts.forEachEdge(p, (x, y) -> {
            if (individuals.contains(x) && individuals.contains(y)) {
              add(out, Triple.create(x, p, y), asserted, known);
            }
          });
        }
      }
    }
    if (settings.classHierarchy()) {
      for (Node c : sig.all(Kind.CLASS)) {
        for (Node d : hierarchies.aboveClass(c)) {
          boolean equivalent = hierarchies.aboveClass(d).contains(c);
          add(out, Triple.create(c, equivalent ? Vocabulary.EQUIVALENT_CLASS : Vocabulary.SUB_CLASS_OF, d),
              asserted, known);
        }
      }
    }
    if (settings.propertyHierarchy()) {
      for (Node p : properties) {
        for (Node q : hierarchies.aboveProperty(p)) {
          boolean equivalent = hierarchies.aboveProperty(q).contains(p);
          add(out, Triple.create(p, equivalent ? Vocabulary.EQUIVALENT_PROPERTY : Vocabulary.SUB_PROPERTY_OF, q),
              asserted, known);
        }
      }
    }
    return out;
  }

  private static Set<Node> individuals(Signature sig, Collection<String> iris) {
    if (iris == null) {
      return sig.all(Kind.INDIVIDUAL);
    }
    Set<Node> out = new LinkedHashSet<>(iris.size());
    iris.forEach(i -> out.add(NodeFactory.createURI(i)));
    return out;
  }

  private static void add(Graph out, Triple t, Graph asserted, Graph known) {
    if (!asserted.contains(t) && (known == null || !known.contains(t))) {
      out.add(t);
    }
  }
}
