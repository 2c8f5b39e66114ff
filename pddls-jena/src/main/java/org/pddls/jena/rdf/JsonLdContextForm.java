package org.pddls.jena.rdf;

/** How a PDDL-JSON-LD document gives its {@code @context}. */
public enum JsonLdContextForm {
  /**
   * The whole context in the document, with every name bound to its IRI and only JSON-LD features that
   * mainstream processors read alike: any processor reads it without fetching anything. The default.
   */
  EMBEDDED,
  /**
   * The vocabulary context by its IRI ({@link PddlVocabulary#CONTEXT_IRI}) followed by the document's own
   * {@code :context}: shorter, for readers that are given (or serve) the vocabulary context.
   */
  REFERENCE
}
