package org.pddls.reasoning.pipeline.internal;

import java.util.AbstractSet;
import java.util.Collections;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import org.pddls.reasoning.pipeline.Provenance;
import org.apache.jena.graph.Triple;

/**
 * The triples a run added, as a set in order of addition, over the run's list and ledger without a hash set
 * of its own: a triple of the ledger was added by the run exactly when it was not asserted (the asserted
 * ones enter the ledger first, and nothing else enters it as asserted).
 */
final class AddedTriples extends AbstractSet<Triple> {

  private final List<Triple> order;
  private final Map<Triple, Provenance> ledger;

  AddedTriples(List<Triple> order, Map<Triple, Provenance> ledger) {
    this.order = Collections.unmodifiableList(order);
    this.ledger = ledger;
  }

  @Override
  public Iterator<Triple> iterator() {
    return order.iterator();
  }

  @Override
  public int size() {
    return order.size();
  }

  @Override
  public boolean contains(Object o) {
    Provenance p = ledger.get(o);
    return p != null && !(p instanceof Provenance.Asserted);
  }
}
