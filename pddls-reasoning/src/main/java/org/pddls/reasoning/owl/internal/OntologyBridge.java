package org.pddls.reasoning.owl.internal;

import java.util.HashMap;
import java.util.Iterator;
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
import org.apache.jena.vocabulary.XSD;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.kb.KnowledgeException;
import org.pddls.reasoning.kb.internal.OfflineOwlApi;
import org.semanticweb.owlapi.formats.TurtleDocumentFormat;
import org.semanticweb.owlapi.model.IRI;
import org.semanticweb.owlapi.model.NodeID;
import org.semanticweb.owlapi.model.OWLAxiom;
import org.semanticweb.owlapi.model.OWLDeclarationAxiom;
import org.semanticweb.owlapi.model.OWLEntity;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyCreationException;
import org.semanticweb.owlapi.model.OWLOntologyManager;
import org.semanticweb.owlapi.model.parameters.Imports;
import org.semanticweb.owlapi.rdf.rdfxml.parser.OWLRDFConsumer;
import org.semanticweb.owlapi.reasoner.ReasonerInterruptedException;

/**
 * Jena graph → OWL API ontology, through the OWL API's own RDF-to-OWL mapping: the triples are handed to
 * its RDF consumer (the part of its RDF/XML and Turtle parsers that maps triples to axioms) one by one, as
 * its Turtle parser would hand them, blank nodes named as that parser names them. No text is
 * written and parsed back: that would cost a large knowledge base's cold start dearly, and the parsers refuse
 * an empty document, which an empty graph would be.
 * {@code owl:imports} triples are left out: the knowledge base already merged the import closure.
 *
 * <p>The mapping takes time in proportion to the triples and runs as a {@link Watchdog} task: it stops between
 * triples once its thread is interrupted ({@link ReasonerInterruptedException}, which the watchdog reads as
 * the task's timeout).
 */
final class OntologyBridge {

  private static final Node IMPORTS = OWL.imports.asNode();
  private static final String XSD_STRING = XSD.xstring.getURI();
  private static final String LANG_STRING = RDF.langString.getURI();
  private static int counter;

  private OntologyBridge() {}

  static OWLOntology toOntology(OWLOntologyManager manager, Graph graph, Iterator<Triple> prelude) {
    IRI iri = IRI.create("urn:pddls:owl:bridge:" + next());
    OWLOntology ontology = null;
    try {
      // Anonymous, as the OWL API's loader makes it: the consumer gives it the IRI of the graph's
      // owl:Ontology header, if any.
      ontology = manager.createOntology();
      OWLRDFConsumer consumer = new OWLRDFConsumer(ontology, OfflineOwlApi.loaderConfiguration(10_000));
      TurtleDocumentFormat format = new TurtleDocumentFormat();
      consumer.setOntologyFormat(format);
      consumer.startModel(iri);
      Map<String, IRI> iris = new HashMap<>();
      prelude.forEachRemaining(t -> feed(consumer, t, iris));
      int[] fed = {0};
      graph.find().forEachRemaining(t -> {
        if ((++fed[0] & 1023) == 0 && Thread.currentThread().isInterrupted()) {
          throw new ReasonerInterruptedException("the mapping to OWL was interrupted");
        }
        if (!t.getPredicate().equals(IMPORTS)) {
          feed(consumer, t, iris);
        }
      });
      consumer.endModel();
      manager.setOntologyFormat(ontology, format);
      return ontology;
    } catch (ReasonerInterruptedException e) {
      manager.removeOntology(ontology);
      throw e;
    } catch (OWLOntologyCreationException | RuntimeException e) {
      if (ontology != null) {
        manager.removeOntology(ontology);
      }
      throw new KnowledgeException(
          Diagnostic.error(SourceSpan.NONE, "owl-mapping",
              "the OWL API cannot read the knowledge as OWL: " + String.valueOf(e.getMessage()).lines().findFirst().orElse(""),
              "check the knowledge with an OWL tool (e.g. Protégé)"));
    }
  }

  private static void feed(OWLRDFConsumer consumer, Triple t, Map<String, IRI> iris) {
    IRI s = resource(t.getSubject(), iris);
    IRI p = resource(t.getPredicate(), iris);
    Node o = t.getObject();
    if (!o.isLiteral()) {
      consumer.statementWithResourceValue(s, p, resource(o, iris));
      return;
    }
    String lang = o.getLiteralLanguage();
    String datatype = o.getLiteralDatatypeURI();
    if (lang != null && !lang.isEmpty()) {
      consumer.statementWithLiteralValue(s, p, o.getLiteralLexicalForm(), lang, null);
    } else if (datatype == null || datatype.equals(XSD_STRING) || datatype.equals(LANG_STRING)) {
      // A plain literal, as the Turtle parser reads "abc" (Jena 5 types it xsd:string).
      consumer.statementWithLiteralValue(s, p, o.getLiteralLexicalForm(), null, null);
    } else {
      consumer.statementWithLiteralValue(s, p, o.getLiteralLexicalForm(), null, iris.computeIfAbsent(datatype, IRI::create));
    }
  }

  /** An IRI, or a blank node under the name the OWL API's Turtle parser gives {@code _:label}. */
  private static IRI resource(Node n, Map<String, IRI> iris) {
    if (n.isURI()) {
      return iris.computeIfAbsent(n.getURI(), IRI::create);
    }
    if (n.isBlank()) {
      return iris.computeIfAbsent("_:" + n.getBlankNodeLabel(), k -> IRI.create(NodeID.getIRIFromNodeID(k)));
    }
    throw new IllegalArgumentException("an RDF node the OWL mapping has no reading for: " + n);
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
