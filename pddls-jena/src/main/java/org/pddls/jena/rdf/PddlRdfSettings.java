package org.pddls.jena.rdf;

import com.apicatalog.jsonld.loader.DocumentLoader;

/**
 * Typed settings of the JSON-LD and RDF conversions.
 *
 * @param contextLoader loads the context documents a document's {@code :context} references (e.g. the
 *     catalog-backed loader of {@code org.pddls.jena.context}); null refuses every reference. The vocabulary
 *     context is always served from the class path, whatever this is.
 * @param maxErrors errors reported before giving up on an input
 */
public record PddlRdfSettings(DocumentLoader contextLoader, int maxErrors) {
  public static final PddlRdfSettings DEFAULT = new PddlRdfSettings(null, 100);

  public PddlRdfSettings withContextLoader(DocumentLoader loader) {
    return new PddlRdfSettings(loader, maxErrors);
  }
}
