package org.pddls.jena.rdf.internal;

import org.apache.jena.riot.Lang;

/** {@code ntriples}: the document's RDF graph in N-Triples. */
public final class NTriplesDocumentFormat extends RdfDocumentFormat {
  public NTriplesDocumentFormat() {
    super("ntriples", ".nt", Lang.NTRIPLES);
  }
}
