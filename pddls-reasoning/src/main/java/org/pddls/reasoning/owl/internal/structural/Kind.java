package org.pddls.reasoning.owl.internal.structural;

/** What an IRI is under the OWL API's RDF mapping of the fragment (an IRI may be several: punning). */
enum Kind {
  CLASS, OBJECT_PROPERTY, DATA_PROPERTY, ANNOTATION_PROPERTY, INDIVIDUAL, ONTOLOGY;

  boolean property() {
    return this == OBJECT_PROPERTY || this == DATA_PROPERTY || this == ANNOTATION_PROPERTY;
  }
}
