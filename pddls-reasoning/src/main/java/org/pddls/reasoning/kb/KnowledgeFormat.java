package org.pddls.reasoning.kb;

import java.util.List;
import java.util.Locale;
import java.util.Optional;

/**
 * The syntaxes a knowledge file may be written in. RDF syntaxes are read by Jena RIOT; the three OWL 2
 * syntaxes that are not RDF are read by the OWL API and turned into triples by its RDF mapping.
 */
public enum KnowledgeFormat {
  TURTLE(false, "ttl", "turtle"),
  N_TRIPLES(false, "nt"),
  RDF_XML(false, "rdf", "rdfxml", "xml"),
  JSON_LD(false, "jsonld", "json"),
  OWL_FUNCTIONAL(true, "ofn", "fss", "owf"),
  MANCHESTER(true, "omn", "manchester"),
  OWL_XML(true, "owx", "owlxml");

  private final boolean owlApi;
  private final List<String> extensions;

  KnowledgeFormat(boolean owlApi, String... extensions) {
    this.owlApi = owlApi;
    this.extensions = List.of(extensions);
  }

  /** True when the OWL API parses it (OWL functional, Manchester, OWL/XML), false when Jena RIOT does. */
  public boolean readByOwlApi() {
    return owlApi;
  }

  public List<String> extensions() {
    return extensions;
  }

  /**
   * The format a file name's extension names. {@code .owl} names none: Protégé writes RDF/XML, OWL/XML and
   * functional syntax under it, so its content decides.
   */
  public static Optional<KnowledgeFormat> byExtension(String fileName) {
    int dot = fileName.lastIndexOf('.');
    if (dot < 0) {
      return Optional.empty();
    }
    String ext = fileName.substring(dot + 1).toLowerCase(Locale.ROOT);
    for (KnowledgeFormat f : values()) {
      if (f.extensions.contains(ext)) {
        return Optional.of(f);
      }
    }
    return Optional.empty();
  }
}
