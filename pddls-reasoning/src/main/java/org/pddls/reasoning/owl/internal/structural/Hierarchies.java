package org.pddls.reasoning.owl.internal.structural;

import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.Map;
import java.util.Set;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;

/**
 * The class and object property hierarchies between named terms, each decided by a hypothesis: C is below D
 * iff a fresh individual that is a C is a D in the closure over the knowledge's facts (their least model, so
 * what holds of the fresh individual holds of every C), and p below q iff a fresh p-edge is a q-edge. A
 * hypothesis that meets an inconsistency means an unsatisfiable class or property, which HermiT reports in
 * its own way ({@link Beyond} from here).
 */
final class Hierarchies {

  private final Map<Node, Set<Node>> classes;
  private final Map<Node, Set<Node>> properties;

  private Hierarchies(Map<Node, Set<Node>> classes, Map<Node, Set<Node>> properties) {
    this.classes = classes;
    this.properties = properties;
  }

  /**
   * @param facts the closed facts the hypotheses are laid over (left unchanged)
   * @param clock the call's clock, ticked by every hypothesis's closure
   */
  static Hierarchies of(Signature sig, Facts facts, boolean ofClasses, boolean ofProperties, Runnable clock) {
    Map<Node, Set<Node>> classes = new HashMap<>();
    Map<Node, Set<Node>> properties = new HashMap<>();
    if (ofClasses) {
      for (Node c : sig.all(Kind.CLASS)) {
        Node fresh = NodeFactory.createBlankNode();
        Closure hypothesis = new Closure(sig.rules, new Facts(facts), clock);
        hypothesis.type(fresh, c);
        Set<Node> above = new LinkedHashSet<>(hypothesis.run().facts().types(fresh));
        above.remove(c);
        classes.put(c, above);
      }
    }
    if (ofProperties) {
      Set<Node> all = sig.all(Kind.OBJECT_PROPERTY);
      for (Node p : all) {
        Node a = NodeFactory.createBlankNode();
        Node b = NodeFactory.createBlankNode();
        Closure hypothesis = new Closure(sig.rules, new Facts(facts), clock);
        hypothesis.edge(p, a, b);
        Facts f = hypothesis.run().facts();
        Set<Node> above = new LinkedHashSet<>();
        for (Node q : all) {
          if (!q.equals(p) && f.hasEdge(q, a, b)) {
            above.add(q);
          }
        }
        properties.put(p, above);
      }
    }
    return new Hierarchies(classes, properties);
  }

  /** The named classes strictly above or equivalent to {@code c} (owl:Thing left out). */
  Set<Node> aboveClass(Node c) {
    return classes.getOrDefault(c, Set.of());
  }

  /** The named object properties strictly above or equivalent to {@code p}. */
  Set<Node> aboveProperty(Node p) {
    return properties.getOrDefault(p, Set.of());
  }

  boolean entails(Node s, Node predicate, Node o) {
    if (predicate.equals(Vocabulary.SUB_CLASS_OF)) {
      return s.equals(o) || aboveClass(s).contains(o);
    }
    if (predicate.equals(Vocabulary.EQUIVALENT_CLASS)) {
      return s.equals(o) || (aboveClass(s).contains(o) && aboveClass(o).contains(s));
    }
    if (predicate.equals(Vocabulary.SUB_PROPERTY_OF)) {
      return s.equals(o) || aboveProperty(s).contains(o);
    }
    return s.equals(o) || (aboveProperty(s).contains(o) && aboveProperty(o).contains(s));
  }
}
