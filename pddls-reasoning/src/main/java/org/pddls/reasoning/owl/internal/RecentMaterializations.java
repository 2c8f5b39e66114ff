package org.pddls.reasoning.owl.internal;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.Iterator;
import java.util.Objects;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.pddls.reasoning.kb.internal.Graphs;
import org.semanticweb.owlapi.model.OWLAxiom;

/**
 * The last few materializations of a warm reasoner, so that the same question asked again is answered
 * without HermiT: a control loop re-resolving an unchanged scene asks OWL → CP → OWL's two steps again and
 * again, and since the two steps push different extra axioms (the second one has the established facts),
 * without this each call would swap HermiT's ABox twice (a full reload when HermiT cannot apply the
 * change incrementally, e.g. with nominals). A materialization is a function of the base (fixed), the extra axioms
 * HermiT is given, the individuals and properties asked about, and the caller's graph (what it asserts is
 * left out of the answer): all four are compared exactly. Only small caller graphs are kept (a copy each).
 */
final class RecentMaterializations {

  private static final int ENTRIES = 4;
  private static final int MAX_TRIPLES = 20_000;

  private record Entry(Set<OWLAxiom> extra, Set<String> individuals, Set<String> properties, Graph data,
      Graph inferred) {}

  private final Deque<Entry> entries = new ArrayDeque<>();

  /** The inferred triples of an identical earlier question (the graph is the cache's own: copy it), or null. */
  Graph find(Set<OWLAxiom> extra, Set<String> individuals, Set<String> properties, Graph data) {
    if (data.size() > MAX_TRIPLES) {
      return null;
    }
    for (Iterator<Entry> it = entries.iterator(); it.hasNext(); ) {
      Entry e = it.next();
      if (e.extra().equals(extra) && Objects.equals(e.individuals(), individuals)
          && Objects.equals(e.properties(), properties) && sameTriples(e.data(), data)) {
        it.remove();
        entries.addFirst(e);
        return e.inferred();
      }
    }
    return null;
  }

  void remember(Set<OWLAxiom> extra, Set<String> individuals, Set<String> properties, Graph data, Graph inferred) {
    if (data.size() > MAX_TRIPLES) {
      return;
    }
    if (entries.size() == ENTRIES) {
      entries.removeLast();
    }
    entries.addFirst(new Entry(extra, individuals, properties, copy(data), copy(inferred)));
  }

  private static boolean sameTriples(Graph kept, Graph data) {
    return kept.size() == data.size() && data.find().filterDrop(kept::contains).toList().isEmpty();
  }

  private static Graph copy(Graph g) {
    Graph out = Graphs.newGraph();
    g.find().forEachRemaining(out::add);
    return out;
  }
}
