package org.pddls.reasoning.cp.internal;

import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.graph.impl.WrappedGraph;
import org.apache.jena.query.QueryCancelledException;
import org.apache.jena.util.iterator.ExtendedIterator;

/**
 * A graph whose every lookup, and every 256th triple a lookup yields, asks the monitor whether time is up,
 * and stops with {@link QueryCancelledException} if so. TopBraid polls its monitor only between rules and
 * focus nodes; one SPARQL query inside a rule (a cross product) reads the data graph throughout, so this
 * bounds it too.
 */
final class DeadlineGraph extends WrappedGraph {

  private static final int EVERY = 256;
  private final DeadlineMonitor monitor;

  DeadlineGraph(Graph base, DeadlineMonitor monitor) {
    super(base);
    this.monitor = monitor;
  }

  @Override
  public ExtendedIterator<Triple> find(Triple m) {
    check();
    return watched(super.find(m));
  }

  @Override
  public ExtendedIterator<Triple> find(Node s, Node p, Node o) {
    check();
    return watched(super.find(s, p, o));
  }

  private ExtendedIterator<Triple> watched(ExtendedIterator<Triple> it) {
    int[] seen = {0};
    return it.filterKeep(t -> {
      if (++seen[0] % EVERY == 0) {
        check();
      }
      return true;
    });
  }

  private void check() {
    if (monitor.isCanceled()) {
      throw new QueryCancelledException();
    }
  }
}
