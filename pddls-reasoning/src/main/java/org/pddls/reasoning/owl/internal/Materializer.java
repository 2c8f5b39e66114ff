package org.pddls.reasoning.owl.internal;

import java.util.List;
import java.util.Set;
import java.util.stream.Collectors;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.OWL;
import org.apache.jena.vocabulary.RDF;
import org.apache.jena.vocabulary.RDFS;
import org.pddls.reasoning.kb.internal.Graphs;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.semanticweb.HermiT.Reasoner;
import org.semanticweb.owlapi.model.OWLClass;
import org.semanticweb.owlapi.model.OWLEntity;
import org.semanticweb.owlapi.model.OWLNamedIndividual;
import org.semanticweb.owlapi.model.OWLObjectProperty;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.parameters.Imports;

/**
 * Reads HermiT's answers into triples, keeping only those not asserted. Per individual: its types (all,
 * not only direct ones, without {@code owl:Thing}), its same individuals, and for each named object
 * property its values among the individuals asked for — |individuals| × |properties| questions, never the
 * N² pairs. Then the class and property hierarchies between named entities.
 */
final class Materializer {

  private final Reasoner reasoner;
  private final OWLOntology ontology;
  private final ReasonerSettings settings;
  private final Graph asserted;
  private final Graph extra;
  private final Graph out = Graphs.newGraph();

  Materializer(Reasoner reasoner, OWLOntology ontology, ReasonerSettings settings, Graph asserted, Graph extra) {
    this.reasoner = reasoner;
    this.ontology = ontology;
    this.settings = settings;
    this.asserted = asserted;
    this.extra = extra;
  }

  Graph run(Set<OWLNamedIndividual> individuals) {
    List<OWLObjectProperty> properties =
        ontology.objectPropertiesInSignature(Imports.INCLUDED)
            .filter(p -> !p.isOWLTopObjectProperty() && !p.isOWLBottomObjectProperty())
            .collect(Collectors.toList());
    // HermiT answers the first getObjectPropertyValues (or isEntailed) of a property by computing all its
    // instances in the ABox, then from that cache: measured, one question per pair is no cheaper.
    for (OWLNamedIndividual i : individuals) {
      checkInterrupted();
      Node s = node(i);
      reasoner.getTypes(i, false).entities()
          .filter(c -> !c.isOWLThing())
          .forEach(c -> add(s, RDF.type.asNode(), node(c)));
      reasoner.getSameIndividuals(i).entities()
          .filter(j -> !j.equals(i))
          .forEach(j -> add(s, OWL.sameAs.asNode(), node(j)));
      if (settings.propertyAssertions()) {
        for (OWLObjectProperty p : properties) {
          Node pn = node(p);
          reasoner.getObjectPropertyValues(i, p).entities()
              .filter(individuals::contains)
              .forEach(j -> add(s, pn, node(j)));
        }
      }
    }
    if (settings.classHierarchy()) {
      classes();
    }
    if (settings.propertyHierarchy()) {
      properties(properties);
    }
    return out;
  }

  private void classes() {
    for (OWLClass c : ontology.classesInSignature(Imports.INCLUDED).collect(Collectors.toList())) {
      if (c.isOWLThing() || c.isOWLNothing()) {
        continue;
      }
      Node cn = node(c);
      reasoner.getEquivalentClasses(c).entities()
          .filter(d -> !d.equals(c) && !d.isOWLThing() && !d.isOWLNothing())
          .forEach(d -> add(cn, OWL.equivalentClass.asNode(), node(d)));
      reasoner.getSuperClasses(c, false).entities()
          .filter(d -> !d.isOWLThing())
          .forEach(d -> add(cn, RDFS.subClassOf.asNode(), node(d)));
    }
  }

  private void properties(List<OWLObjectProperty> properties) {
    for (OWLObjectProperty p : properties) {
      Node pn = node(p);
      reasoner.getEquivalentObjectProperties(p).entities()
          .filter(q -> q.isNamed() && !q.equals(p) && !q.isOWLTopObjectProperty() && !q.isOWLBottomObjectProperty())
          .forEach(q -> add(pn, OWL.equivalentProperty.asNode(), node(q.asOWLObjectProperty())));
      reasoner.getSuperObjectProperties(p, false).entities()
          .filter(q -> q.isNamed() && !q.isOWLTopObjectProperty())
          .forEach(q -> add(pn, RDFS.subPropertyOf.asNode(), node(q.asOWLObjectProperty())));
    }
  }

  private void add(Node s, Node p, Node o) {
    Triple t = Triple.create(s, p, o);
    if (!asserted.contains(t) && (extra == null || !extra.contains(t))) {
      out.add(t);
    }
  }

  private static Node node(OWLEntity e) {
    return NodeFactory.createURI(e.getIRI().toString());
  }

  private static void checkInterrupted() {
    if (Thread.currentThread().isInterrupted()) {
      throw new org.semanticweb.owlapi.reasoner.ReasonerInterruptedException("interrupted");
    }
  }
}
