package org.pddls.reasoning.owl.internal;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.util.Iterator;
import java.util.List;
import java.util.Set;
import java.util.stream.Collectors;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.riot.RDFFormat;
import org.apache.jena.riot.system.StreamRDF;
import org.apache.jena.riot.system.StreamRDFWriter;
import org.apache.jena.vocabulary.RDFS;
import org.apache.jena.vocabulary.OWL;
import org.apache.jena.vocabulary.RDF;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.kb.KnowledgeException;
import org.pddls.reasoning.kb.internal.OfflineOwlApi;
import org.semanticweb.owlapi.formats.TurtleDocumentFormat;
import org.semanticweb.owlapi.io.StreamDocumentSource;
import org.semanticweb.owlapi.model.IRI;
import org.semanticweb.owlapi.model.OWLAxiom;
import org.semanticweb.owlapi.model.OWLDeclarationAxiom;
import org.semanticweb.owlapi.model.OWLEntity;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyCreationException;
import org.semanticweb.owlapi.model.OWLOntologyManager;
import org.semanticweb.owlapi.model.parameters.Imports;

/**
 * Jena graph → OWL API ontology, through the OWL API's own RDF-to-OWL mapping: the triples are written as
 * N-Triples (no {@code PREFIX} lines, which the OWL API's Turtle parser rejects) into a buffer that its
 * Turtle parser reads. {@code owl:imports} triples are left out: the knowledge base already merged the
 * import closure.
 */
final class OntologyBridge {

  private static final Node IMPORTS = OWL.imports.asNode();
  private static int counter;

  private OntologyBridge() {}

  static OWLOntology toOntology(OWLOntologyManager manager, Graph graph, Iterator<Triple> prelude) {
    ByteArrayOutputStream buffer = new ByteArrayOutputStream(Math.max(1024, graph.size() * 96));
    StreamRDF writer = StreamRDFWriter.getWriterStream(buffer, RDFFormat.NTRIPLES_UTF8);
    writer.start();
    prelude.forEachRemaining(writer::triple);
    graph.find().forEachRemaining(t -> {
      if (!t.getPredicate().equals(IMPORTS)) {
        writer.triple(t);
      }
    });
    writer.finish();
    String iri = "urn:pddls:owl:bridge:" + next();
    try {
      return manager.loadOntologyFromOntologyDocument(
          new StreamDocumentSource(new ByteArrayInputStream(buffer.toByteArray()), IRI.create(iri),
              new TurtleDocumentFormat(), null),
          OfflineOwlApi.loaderConfiguration(10_000));
    } catch (OWLOntologyCreationException e) {
      throw new KnowledgeException(
          Diagnostic.error(SourceSpan.NONE, "owl-mapping",
              "the OWL API cannot read the knowledge as OWL: " + String.valueOf(e.getMessage()).lines().findFirst().orElse(""),
              "check the knowledge with an OWL tool (e.g. Protégé)"));
    }
  }

  /**
   * Axioms of extra triples (a problem's facts), read in the vocabulary of {@code base}: the declarations of
   * the base entities they use go first, so that {@code a p b} is an object property assertion when the
   * base declares {@code p} an object property.
   */
  static Set<OWLAxiom> axiomsOf(OWLOntologyManager manager, OWLOntology base, Graph extra) {
    Set<String> used = new java.util.HashSet<>();
    extra.find().forEachRemaining(t -> {
      for (Node n : new Node[] {t.getSubject(), t.getPredicate(), t.getObject()}) {
        if (n.isURI()) {
          used.add(n.getURI());
        }
      }
    });
    // One pass over the base signature: entitiesInSignature(iri) scans the whole signature per call, which
    // for a few thousand used IRIs was quadratic.
    java.util.Map<String, List<OWLEntity>> byIri = base.signature(Imports.INCLUDED)
        .filter(e -> used.contains(e.getIRI().toString()))
        .collect(Collectors.groupingBy(e -> e.getIRI().toString()));
    Set<OWLDeclarationAxiom> declarations =
        used.stream()
            .flatMap(iri -> byIri.getOrDefault(iri, List.of()).stream())
            .filter(e -> !e.isBuiltIn())
            .map(e -> manager.getOWLDataFactory().getOWLDeclarationAxiom(e))
            .collect(Collectors.toSet());
    Iterator<Triple> prelude =
        declarations.stream()
            .map(d -> Triple.create(
                NodeFactory.createURI(d.getEntity().getIRI().toString()),
                RDF.type.asNode(),
                NodeFactory.createURI(declaredType(d.getEntity()))))
            .iterator();
    OWLOntology o = toOntology(manager, extra, prelude);
    try {
      return o.axioms().collect(Collectors.toSet());
    } finally {
      manager.removeOntology(o);
    }
  }

  private static String declaredType(OWLEntity e) {
    if (e.isOWLClass()) return OWL.Class.getURI();
    if (e.isOWLObjectProperty()) return OWL.ObjectProperty.getURI();
    if (e.isOWLDataProperty()) return OWL.DatatypeProperty.getURI();
    if (e.isOWLAnnotationProperty()) return OWL.AnnotationProperty.getURI();
    if (e.isOWLDatatype()) return RDFS.Datatype.getURI();
    return OWL.NamedIndividual.getURI();
  }

  private static synchronized int next() {
    return ++counter;
  }
}
