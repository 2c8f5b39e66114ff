package org.pddls.reasoning.owl.internal;

import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.RDF;
import org.semanticweb.owlapi.model.EntityType;
import org.semanticweb.owlapi.model.IRI;
import org.semanticweb.owlapi.model.OWLAxiom;
import org.semanticweb.owlapi.model.OWLClass;
import org.semanticweb.owlapi.model.OWLDataFactory;
import org.semanticweb.owlapi.model.OWLNamedIndividual;
import org.semanticweb.owlapi.model.OWLObjectProperty;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.parameters.Imports;

/** A ground fact as the two OWL axioms an entailment check asks about: the fact and its negation. */
final class FactAxioms {

  private FactAxioms() {}

  /**
   * {@code {fact, negation}}, or null when OWL cannot state the fact as an object-level assertion (its
   * predicate is a data or annotation property of the ontology, so no individual-to-individual fact).
   */
  static OWLAxiom[] of(OWLDataFactory df, OWLOntology ontology, Triple fact) {
    OWLNamedIndividual subject = df.getOWLNamedIndividual(iri(fact.getSubject()));
    if (fact.getPredicate().equals(RDF.type.asNode())) {
      OWLClass c = df.getOWLClass(iri(fact.getObject()));
      return new OWLAxiom[] {
        df.getOWLClassAssertionAxiom(c, subject),
        df.getOWLClassAssertionAxiom(df.getOWLObjectComplementOf(c), subject)
      };
    }
    IRI p = iri(fact.getPredicate());
    if (ontology.containsEntityInSignature(p, Imports.INCLUDED)
        && !ontology.containsObjectPropertyInSignature(p, Imports.INCLUDED)) {
      return null;
    }
    OWLObjectProperty property = df.getOWLEntity(EntityType.OBJECT_PROPERTY, p);
    OWLNamedIndividual object = df.getOWLNamedIndividual(iri(fact.getObject()));
    return new OWLAxiom[] {
      df.getOWLObjectPropertyAssertionAxiom(property, subject, object),
      df.getOWLNegativeObjectPropertyAssertionAxiom(property, subject, object)
    };
  }

  private static IRI iri(Node n) {
    if (!n.isURI()) {
      throw new IllegalArgumentException("not an IRI: " + n);
    }
    return IRI.create(n.getURI());
  }
}
