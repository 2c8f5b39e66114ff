package org.pddls.reasoning.owl.internal;

import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.util.iterator.ExtendedIterator;
import org.apache.jena.vocabulary.OWL2;
import org.apache.jena.vocabulary.RDF;
import org.apache.jena.vocabulary.RDFS;
import org.apache.jena.vocabulary.XSD;
import org.semanticweb.owlapi.model.EntityType;
import org.semanticweb.owlapi.model.IRI;
import org.semanticweb.owlapi.model.OWLAxiom;
import org.semanticweb.owlapi.model.OWLDataFactory;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.parameters.Imports;
import org.semanticweb.owlapi.reasoner.ReasonerInterruptedException;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The axioms of plain ABox triples, built directly instead of through the OWL API's RDF parser (which
 * {@link OntologyBridge#axiomsOf} uses): a problem's facts are {@code a rdf:type owl:NamedIndividual},
 * {@code a rdf:type C} and {@code a p b}, and writing them as N-Triples for the OWL API's Turtle parser to
 * read them back was most of a warm resolution of the paper's pegs and holes (and 6,000 triples' worth at
 * the scaled one). The mapping is the OWL 2 RDF mapping's for these forms, in the vocabulary of the base
 * ontology the parser path would declare first:
 * <ul>
 *   <li>{@code a rdf:type owl:NamedIndividual} → {@code Declaration(NamedIndividual(a))};
 *   <li>{@code a rdf:type C}, {@code C} a class of the base (possibly punned as an individual, never a
 *       datatype) or unknown to it → {@code ClassAssertion(C, a)};
 *   <li>{@code a p b}, {@code p} an object property of the base (never a data or annotation property) → {@code
 *       ObjectPropertyAssertion(p, a, b)}.
 * </ul>
 * Subjects and objects must be IRIs that the base knows as individuals or not at all. Any other triple
 * (literals, blank nodes, built-in vocabulary, punned or undeclared properties) makes {@link #of} answer
 * null, and the caller takes the parser path for the whole graph. Runs as a {@link Watchdog} task: it stops
 * once its thread is interrupted.
 */
final class AboxAxioms {

  private static final List<String> BUILT_IN = List.of(RDF.getURI(), RDFS.getURI(), OWL2.getURI(), XSD.getURI());

  private static final Logger LOG = LoggerFactory.getLogger(AboxAxioms.class);

  private final OWLDataFactory df;
  /** The kinds of entity each IRI of the base signature is (several when punned). */
  private final Map<String, Set<EntityType<?>>> kinds = new HashMap<>();

  AboxAxioms(OWLOntology base, OWLDataFactory df) {
    this.df = df;
    base.signature(Imports.INCLUDED).forEach(e ->
        kinds.computeIfAbsent(e.getIRI().toString(), k -> new HashSet<>()).add(e.getEntityType()));
  }

  /** The axioms of {@code extra}, or null when a triple is not of the forms above. */
  Set<OWLAxiom> of(Graph extra) {
    Set<OWLAxiom> out = new HashSet<>();
    ExtendedIterator<Triple> it = extra.find();
    try {
      while (it.hasNext()) {
        if ((out.size() & 1023) == 1023 && Thread.currentThread().isInterrupted()) {
          throw new ReasonerInterruptedException("building the facts' axioms was interrupted");
        }
        Triple t = it.next();
        OWLAxiom a = axiom(t);
        if (a == null) {
          LOG.debug("ABox axioms: {} is not plain, parsing the {} extra triples", t, extra.size());
          return null;
        }
        out.add(a);
      }
    } finally {
      it.close();
    }
    return out;
  }

  private OWLAxiom axiom(Triple t) {
    Node s = t.getSubject();
    Node p = t.getPredicate();
    Node o = t.getObject();
    if (!s.isURI() || !o.isURI() || !p.isURI() || !individualOrUnknown(s.getURI())) {
      return null;
    }
    if (p.equals(RDF.type.asNode())) {
      String c = o.getURI();
      if (c.equals(OWL2.NamedIndividual.getURI())) {
        return df.getOWLDeclarationAxiom(df.getOWLNamedIndividual(IRI.create(s.getURI())));
      }
      Set<EntityType<?>> k = kinds.get(c);
      if (builtIn(c) || (k != null && (!k.contains(EntityType.CLASS) || k.contains(EntityType.DATATYPE)))) {
        return null;
      }
      return df.getOWLClassAssertionAxiom(df.getOWLClass(IRI.create(c)), df.getOWLNamedIndividual(IRI.create(s.getURI())));
    }
    if (builtIn(p.getURI()) || !onlyPropertyKind(kinds.get(p.getURI())) || !individualOrUnknown(o.getURI())) {
      return null;
    }
    return df.getOWLObjectPropertyAssertionAxiom(df.getOWLObjectProperty(IRI.create(p.getURI())),
        df.getOWLNamedIndividual(IRI.create(s.getURI())), df.getOWLNamedIndividual(IRI.create(o.getURI())));
  }

  // Punning (OWL 2 DL lets one IRI name a class and an individual, as IBM's ontology does with
  // shapes:Hole, a class typed owl:Thing) does not make these forms ambiguous; only a second kind of the same
  // role would (a property both object and data property, a class also a datatype).
  private boolean individualOrUnknown(String iri) {
    Set<EntityType<?>> k = kinds.get(iri);
    return k == null ? !builtIn(iri) : k.contains(EntityType.NAMED_INDIVIDUAL);
  }

  private static boolean onlyPropertyKind(Set<EntityType<?>> k) {
    return k != null && k.contains(EntityType.OBJECT_PROPERTY) && !k.contains(EntityType.DATA_PROPERTY)
        && !k.contains(EntityType.ANNOTATION_PROPERTY);
  }

  private static boolean builtIn(String iri) {
    for (String ns : BUILT_IN) {
      if (iri.startsWith(ns)) {
        return true;
      }
    }
    return false;
  }
}
