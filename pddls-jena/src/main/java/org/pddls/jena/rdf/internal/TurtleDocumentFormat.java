package org.pddls.jena.rdf.internal;

import org.apache.jena.riot.Lang;

/** {@code turtle}: the document's RDF graph in Turtle. */
public final class TurtleDocumentFormat extends RdfDocumentFormat {
  public TurtleDocumentFormat() {
    super("turtle", ".ttl", Lang.TURTLE);
  }
}
