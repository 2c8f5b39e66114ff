package org.pddls.reasoning.owl.internal;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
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
 * not only direct ones, without {@code owl:Thing}), its same individuals; then the object property
 * assertions among the individuals asked for (pair by pair or by enumeration: {@link PropertyAssertions});
 * then the class and property hierarchies between named entities.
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

  /**
   * @param propertyIris the object properties whose assertions are materialized; null: all
   * @param ontologyIndividuals how many named individuals the ontology (with the extra facts) has
   */
  Graph run(Set<OWLNamedIndividual> individuals, Set<String> propertyIris, long ontologyIndividuals) {
    List<OWLObjectProperty> properties =
        ontology.objectPropertiesInSignature(Imports.INCLUDED)
            .filter(p -> !p.isOWLTopObjectProperty() && !p.isOWLBottomObjectProperty())
            .collect(Collectors.toList());
    Map<OWLNamedIndividual, Set<OWLClass>> types = new HashMap<>();
    for (OWLNamedIndividual i : individuals) {
      checkInterrupted();
      Node s = node(i);
      Set<OWLClass> ts = reasoner.getTypes(i, false).entities()
          .filter(c -> !c.isOWLThing())
          .collect(Collectors.toSet());
      types.put(i, ts);
      ts.forEach(c -> add(s, RDF.type.asNode(), node(c)));
      reasoner.getSameIndividuals(i).entities()
          .filter(j -> !j.equals(i))
          .forEach(j -> add(s, OWL.sameAs.asNode(), node(j)));
    }
    if (settings.propertyAssertions()) {
      List<OWLObjectProperty> wanted = propertyIris == null ? properties
          : properties.stream().filter(p -> propertyIris.contains(p.getIRI().toString())).toList();
      new PropertyAssertions(reasoner, ontology, settings, types,
          (a, p, b) -> add(node(a), node(p), node(b)))
          .run(wanted, individuals, ontologyIndividuals,
              (a, p) -> {
                checkInterrupted();
                Node s = node(a);
                Node pn = node(p);
                reasoner.getObjectPropertyValues(a, p).entities()
                    .filter(individuals::contains)
                    .forEach(j -> add(s, pn, node(j)));
              },
              (a, p, b) -> isAsserted(Triple.create(node(a), node(p), node(b))));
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
    if (!isAsserted(t)) {
      out.add(t);
    }
  }

  private boolean isAsserted(Triple t) {
    return asserted.contains(t) || (extra != null && extra.contains(t));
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
