package org.pddls.reasoning.pipeline.internal;

import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Triple;
import org.apache.jena.graph.impl.GraphBase;
import org.apache.jena.shared.AddDeniedException;
import org.apache.jena.shared.PrefixMapping;
import org.apache.jena.util.iterator.ExtendedIterator;

/**
 * A read-only view of two graphs that share no triple: finds are the two finds one after the other, without
 * the duplicate check of Jena's {@code Union} (a lookup in the left graph per triple of the right one). The
 * pipeline's ledger guarantees the disjointness: a triple enters one of its graphs only if the ledger lacks
 * it.
 */
final class DisjointUnion extends GraphBase {

  private final Graph left;
  private final Graph right;

  DisjointUnion(Graph left, Graph right) {
    this.left = left;
    this.right = right;
  }

  @Override
  protected ExtendedIterator<Triple> graphBaseFind(Triple m) {
    // Rules of a first round read through here before anything is established: one iterator, not two.
    return right.isEmpty() ? left.find(m) : left.find(m).andThen(right.find(m));
  }

  @Override
  protected boolean graphBaseContains(Triple t) {
    return left.contains(t) || right.contains(t);
  }

  @Override
  protected int graphBaseSize() {
    return left.size() + right.size();
  }

  @Override
  public void performAdd(Triple t) {
    throw new AddDeniedException("the pipeline's view is read-only", t);
  }

  @Override
  protected PrefixMapping createPrefixMapping() {
    return left.getPrefixMapping();
  }
}
