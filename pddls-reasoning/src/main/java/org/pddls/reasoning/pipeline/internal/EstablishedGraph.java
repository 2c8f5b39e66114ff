package org.pddls.reasoning.pipeline.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Predicate;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.graph.impl.GraphBase;
import org.apache.jena.util.iterator.ExtendedIterator;
import org.apache.jena.util.iterator.NullIterator;
import org.apache.jena.util.iterator.WrappedIterator;

/**
 * The triples conditional predicates established, kept apart from the working graph: an index per node
 * position (node → its triples, in order of entry) over a list, and membership answered by the run's
 * ledger. Jena's in-memory graphs bucket the triples of one predicate by {@code Triple.hashCode}, which
 * numbered IRIs make collide (see {@link TripleLedger}): at the scaled pegs and holes (N = 1000) adding the
 * 177,665 {@code insertable} facts to {@code GraphMem2Basic} was half a second of a cold run, against a few
 * list appends here. Only the pipeline adds, and only between reads (a rule's answers are all collected
 * before they are added); readers see it through {@link DisjointUnion}.
 */
final class EstablishedGraph extends GraphBase {

  private final List<Triple> all = new ArrayList<>();
  private final Map<Node, List<Triple>> bySubject = new HashMap<>();
  private final Map<Node, List<Triple>> byPredicate = new HashMap<>();
  private final Map<Node, List<Triple>> byObject = new HashMap<>();
  private final Predicate<Triple> member;

  /** @param member whether a triple is one of those added (the ledger knows, with a better hash) */
  EstablishedGraph(Predicate<Triple> member) {
    this.member = member;
  }

  /** Adds a triple that is in no other graph of the run; the caller's ledger has it already. */
  void enter(Triple t) {
    all.add(t);
    bySubject.computeIfAbsent(t.getSubject(), n -> new ArrayList<>(4)).add(t);
    byPredicate.computeIfAbsent(t.getPredicate(), n -> new ArrayList<>()).add(t);
    byObject.computeIfAbsent(t.getObject(), n -> new ArrayList<>(4)).add(t);
  }

  @Override
  protected ExtendedIterator<Triple> graphBaseFind(Triple m) {
    Node s = m.getMatchSubject();
    Node p = m.getMatchPredicate();
    Node o = m.getMatchObject();
    if (s != null && p != null && o != null) {
      return member.test(m) ? WrappedIterator.create(List.of(m).iterator()) : NullIterator.instance();
    }
    // The most selective index a concrete node gives: a subject's or object's triples before a predicate's.
    List<Triple> candidates = s != null ? bySubject.get(s) : o != null ? byObject.get(o) : p != null ? byPredicate.get(p) : all;
    if (candidates == null) {
      return NullIterator.instance();
    }
    ExtendedIterator<Triple> it = WrappedIterator.create(candidates.iterator());
    boolean exact = (s != null ? 1 : 0) + (p != null ? 1 : 0) + (o != null ? 1 : 0) <= 1;
    return exact ? it : it.filterKeep(m::matches);
  }

  @Override
  protected boolean graphBaseContains(Triple t) {
    return t.isConcrete() ? member.test(t) : graphBaseFind(t).hasNext();
  }

  @Override
  protected int graphBaseSize() {
    return all.size();
  }
}
