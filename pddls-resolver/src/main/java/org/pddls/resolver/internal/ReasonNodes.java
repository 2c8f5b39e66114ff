package org.pddls.resolver.internal;

import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;

/** IRIs as Jena nodes. */
final class ReasonNodes {
  private ReasonNodes() {}

  static Node uri(String iri) {
    return NodeFactory.createURI(iri);
  }
}
