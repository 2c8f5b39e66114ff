package org.pddls.reasoning.owl.internal;

import java.util.ArrayList;
import java.util.Collection;
import java.util.HashMap;
import java.util.Map;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.util.iterator.ExtendedIterator;
import org.apache.jena.vocabulary.OWL2;
import org.apache.jena.vocabulary.RDF;
import org.apache.jena.vocabulary.RDFS;
import org.apache.jena.vocabulary.XSD;
import org.pddls.reasoning.kb.internal.Graphs;

/**
 * Drops, before the OWL bridge, the extra facts that cannot change what HermiT infers: {@code a p b} between
 * known individuals for a property {@code p} that no logical axiom of the knowledge base mentions (no
 * super-property, inverse, domain, range, chain, characteristic, key, disjointness or assertion) and no
 * other extra triple mentions either. In a consistent ontology such an assertion entails only itself (and
 * {@code owl:topObjectProperty(a, b)}, true anyway); it cannot make the ontology inconsistent; and the
 * materialization never reports it, since it is asserted. Rules that establish many facts of a predicate no
 * axiom mentions (the scaled pegs and holes' {@code insertable}) so spare the second HermiT pass from
 * loading them. As soon as the ontology says anything about {@code p}, its facts are pushed to HermiT.
 *
 * <p>Not for entailment questions: there the fact asked about may be one of the extra facts.
 */
public final class InertFacts {

  /** Types that only declare (a characteristic such as {@code owl:TransitiveProperty} is a logical axiom). */
  private static final Set<Node> DECLARATIONS = Set.of(OWL2.ObjectProperty.asNode(), OWL2.DatatypeProperty.asNode(),
      OWL2.AnnotationProperty.asNode(), OWL2.Class.asNode(), OWL2.NamedIndividual.asNode(), RDFS.Class.asNode(),
      RDFS.Datatype.asNode(), RDF.Property.asNode());
  private static final List<String> BUILT_IN = List.of(RDF.getURI(), RDFS.getURI(), OWL2.getURI(), XSD.getURI());

  /** IRIs of the entities that some logical base axiom mentions. */
  private final Set<String> mentioned;
  /** IRIs of the base's named individuals (those facts between them need not declare anything new). */
  private final Set<String> individuals;

  /**
   * @param mentioned the IRIs of the entities some logical axiom of the knowledge base mentions
   * @param individuals the IRIs of the knowledge base's named individuals
   */
  public InertFacts(Set<String> mentioned, Set<String> individuals) {
    this.mentioned = Set.copyOf(mentioned);
    this.individuals = Set.copyOf(individuals);
  }

  /**
   * The triples of {@code data} that {@code asserted} (the knowledge base) lacks, without the inert ones: what
   * HermiT needs to see of {@code data}.
   */
  public Graph extraOf(Graph data, Graph asserted) {
    return extraOf(data, asserted, () -> {});
  }

  /** {@link #extraOf(Graph, Graph)}, calling {@code tick} once per triple looked at: a deadline's check. */
  public Graph extraOf(Graph data, Graph asserted, Runnable tick) {
    Graph out = Graphs.newGraph();
    List<Triple> candidates = new ArrayList<>();
    // The nodes the other triples use: a predicate one of them mentions is not inert, and an individual
    // typed by one of them is known. Keeping a candidate adds its nodes, hence the fixpoint.
    Set<Node> used = new HashSet<>();
    Set<Node> typed = new HashSet<>();
    data.find().forEachRemaining(t -> {
      tick.run();
      if (asserted.contains(t)) {
        return;
      }
      if (candidate(t)) {
        candidates.add(t);
      } else {
        out.add(t);
        use(t, used, typed);
      }
    });
    boolean[] kept = new boolean[candidates.size()];
    boolean changed = true;
    while (changed) {
      changed = false;
      for (int i = 0; i < kept.length; i++) {
        tick.run();
        Triple t = candidates.get(i);
        if (!kept[i] && (used.contains(t.getPredicate()) || !known(t.getSubject(), typed)
            || !known(t.getObject(), typed))) {
          kept[i] = true;
          out.add(t);
          use(t, used, typed);
          changed = true;
        }
      }
    }
    return out;
  }

  /**
   * Whether every one of {@code facts} (all in {@code data}) would be dropped by {@link #extraOf} as inert
   * with the same or a stricter test: its property is a candidate's, and no triple of {@code data} outside
   * {@code asserted} mentions it other than as a declared subject or as the predicate of assertions between
   * known individuals. Asks the graphs' indexes per property and per node, never scans {@code data} (at the scaled
   * pegs and holes, N = 1000, 177,665 facts in a graph of 187,693 triples).
   */
  public boolean allInert(Graph data, Collection<Triple> facts, Graph asserted) {
    Map<Node, Boolean> properties = new HashMap<>();
    Map<Node, Boolean> knownNodes = new HashMap<>();
    for (Triple t : facts) {
      if (!t.getSubject().isURI() || !t.getObject().isURI()) {
        return false;
      }
      // Per property, not per fact: candidate(t)'s tests on the predicate ran a stream per fact.
      Node p = t.getPredicate();
      Boolean inert = properties.get(p);
      if (inert == null) {
        inert = candidate(t) && unmentioned(p, data, asserted, knownNodes);
        properties.put(p, inert);
      }
      if (!inert) {
        return false;
      }
    }
    return true;
  }

  // The knowledge base's own triples count through its logical axioms only (mentioned), as in extraOf: a
  // rule attached to p (p pddls:establishedWith "...") is an annotation and mentions nothing.
  private boolean unmentioned(Node p, Graph data, Graph asserted, Map<Node, Boolean> knownNodes) {
    if (data.find(Node.ANY, Node.ANY, p).filterDrop(asserted::contains).hasNext()
        || data.find(p, Node.ANY, Node.ANY).filterDrop(t -> declaration(t) || asserted.contains(t)).hasNext()) {
      return false;
    }
    ExtendedIterator<Triple> uses = data.find(Node.ANY, p, Node.ANY);
    try {
      while (uses.hasNext()) {
        Triple u = uses.next();
        if (!u.getSubject().isURI() || !u.getObject().isURI()
            || !knownNodes.computeIfAbsent(u.getSubject(), n -> knownIn(n, data))
            || !knownNodes.computeIfAbsent(u.getObject(), n -> knownIn(n, data))) {
          return false;
        }
      }
    } finally {
      uses.close();
    }
    return true;
  }

  /** Known as {@link #extraOf} knows individuals: the base's, or typed in {@code data}. */
  private boolean knownIn(Node n, Graph data) {
    if (individuals.contains(n.getURI())) {
      return true;
    }
    ExtendedIterator<Triple> types = data.find(n, RDF.type.asNode(), Node.ANY);
    try {
      while (types.hasNext()) {
        if (makesIndividual(types.next().getObject())) {
          return true;
        }
      }
      return false;
    } finally {
      types.close();
    }
  }

  /** Whether {@code t} declares an entity ({@code x rdf:type owl:Class} and the like). */
  static boolean declaration(Triple t) {
    return t.getPredicate().equals(RDF.type.asNode()) && DECLARATIONS.contains(t.getObject());
  }

  /** {@code a p b} between IRIs, {@code p} outside the built-in vocabularies and unmentioned by the base. */
  private boolean candidate(Triple t) {
    Node p = t.getPredicate();
    return t.getSubject().isURI() && t.getObject().isURI() && p.isURI() && !builtIn(p.getURI())
        && !mentioned.contains(p.getURI());
  }

  private boolean known(Node individual, Set<Node> typed) {
    return individuals.contains(individual.getURI()) || typed.contains(individual);
  }

  /** A declaration ({@code x rdf:type owl:ObjectProperty}) does not mention {@code x} in the OWL sense. */
  private static void use(Triple t, Set<Node> used, Set<Node> typed) {
    if (!declaration(t)) {
      used.add(t.getSubject());
    }
    used.add(t.getPredicate());
    used.add(t.getObject());
    if (t.getPredicate().equals(RDF.type.asNode()) && makesIndividual(t.getObject())) {
      typed.add(t.getSubject());
    }
  }

  /** Whether {@code x rdf:type type} makes {@code x} a known individual: a class of its own, or owl:NamedIndividual. */
  private static boolean makesIndividual(Node type) {
    return type.isURI() && (!builtIn(type.getURI()) || type.equals(OWL2.NamedIndividual.asNode()));
  }

  /** A loop, not a stream: called for every triple of every call's scene. */
  private static boolean builtIn(String iri) {
    for (String prefix : BUILT_IN) {
      if (iri.startsWith(prefix)) {
        return true;
      }
    }
    return false;
  }
}
