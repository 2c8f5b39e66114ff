package org.pddls.jena.rdf.internal;

import org.apache.jena.rdf.model.Property;
import org.apache.jena.rdf.model.ResourceFactory;
import org.pddls.jena.rdf.PddlVocabulary;

/** The properties of the vocabulary as Jena objects, named by the PDDL-JSON keys they come from. */
final class Terms {
  private Terms() {}

  /** The property a PDDL-JSON key such as {@code pddl:predicate} denotes. */
  static Property p(String key) {
    return ResourceFactory.createProperty(expand(key));
  }

  static String expand(String compact) {
    if (compact.startsWith("pddl:")) {
      return PddlVocabulary.PDDL + compact.substring(5);
    }
    if (compact.startsWith("pddls:")) {
      return PddlVocabulary.PDDLS + compact.substring(6);
    }
    throw new IllegalArgumentException(compact);
  }

  /** {@code uri:pddl#Atom} to {@code pddl:Atom}; null outside the two namespaces. */
  static String compact(String uri) {
    if (uri.startsWith(PddlVocabulary.PDDL)) {
      return "pddl:" + uri.substring(PddlVocabulary.PDDL.length());
    }
    if (uri.startsWith(PddlVocabulary.PDDLS)) {
      return "pddls:" + uri.substring(PddlVocabulary.PDDLS.length());
    }
    return null;
  }
}
