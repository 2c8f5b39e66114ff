package org.pddls.reasoning.owl.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Collections;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Collectors;
import org.apache.jena.graph.Graph;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFParser;
import org.junit.jupiter.api.Test;
import org.pddls.reasoning.kb.internal.Graphs;
import org.pddls.reasoning.kb.internal.OfflineOwlApi;
import org.semanticweb.owlapi.formats.TurtleDocumentFormat;
import org.semanticweb.owlapi.io.StringDocumentSource;
import org.semanticweb.owlapi.model.IRI;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyManager;

/**
 * The bridge hands a Jena graph to the OWL API's RDF consumer triple by triple: it must give the axioms the
 * OWL API's own Turtle parser gives for the same document, for the RDF forms the OWL 2 mapping has (lists,
 * restrictions, reified axioms, typed and language-tagged literals, blank-node class expressions), and an
 * empty graph must give an empty ontology (the parsers refuse an empty document).
 */
class OntologyBridgeTest {

  private static final String PREFIXES = """
      @prefix : <urn:ex:> . @prefix owl: <http://www.w3.org/2002/07/owl#> .
      @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> . @prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
      @prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .
      """;

  private static final String ONTOLOGY = PREFIXES + """
      <urn:ex:onto> a owl:Ontology ; rdfs:label "shapes"@en .
      :Shape a owl:Class . :Round a owl:Class . :Angular a owl:Class . :Part a owl:Class .
      :hasShape a owl:ObjectProperty , owl:FunctionalProperty ; rdfs:domain :Part ; rdfs:range :Shape .
      :partOf a owl:ObjectProperty , owl:TransitiveProperty . :contains a owl:ObjectProperty ; owl:inverseOf :partOf .
      :touches a owl:ObjectProperty , owl:SymmetricProperty .
      :near a owl:ObjectProperty ; owl:propertyChainAxiom ( :partOf :touches ) .
      :size a owl:DatatypeProperty , owl:FunctionalProperty ; rdfs:range xsd:decimal .
      :Shape owl:equivalentClass [ a owl:Class ; owl:unionOf ( :Round :Angular ) ] .
      :Round owl:disjointWith :Angular .
      :RoundPart owl:equivalentClass [ owl:intersectionOf ( :Part [ a owl:Restriction ; owl:onProperty :hasShape ;
          owl:someValuesFrom :Round ] ) ] .
      :SmallPart owl:equivalentClass [ owl:intersectionOf ( :Part [ a owl:Restriction ; owl:onProperty :size ;
          owl:someValuesFrom [ a rdfs:Datatype ; owl:onDatatype xsd:decimal ;
            owl:withRestrictions ( [ xsd:maxInclusive "5.0"^^xsd:decimal ] ) ] ] ) ] .
      :Pair rdfs:subClassOf [ a owl:Restriction ; owl:onProperty :contains ;
          owl:qualifiedCardinality "2"^^xsd:nonNegativeInteger ; owl:onClass :Part ] .
      :Part owl:hasKey ( :size ) .
      :gear a owl:NamedIndividual , :Part ; :size "4.5"^^xsd:decimal ; :hasShape :circle ;
          rdfs:comment "a gear"@en , "plain text" .
      :circle a owl:NamedIndividual , :Round .
      [] a owl:NegativePropertyAssertion ; owl:sourceIndividual :gear ; owl:assertionProperty :touches ;
          owl:targetIndividual :circle .
      [] a owl:AllDifferent ; owl:distinctMembers ( :gear :circle ) .
      [] a owl:Axiom ; owl:annotatedSource :Round ; owl:annotatedProperty rdfs:subClassOf ;
          owl:annotatedTarget :Shape ; rdfs:comment "why" .
      :Round rdfs:subClassOf :Shape .
      """;

  @Test
  void givesTheAxiomsTheOwlApisTurtleParserGives() throws Exception {
    OWLOntologyManager manager = OfflineOwlApi.manager();
    OWLOntology parsed = manager.loadOntologyFromOntologyDocument(
        new StringDocumentSource(ONTOLOGY, IRI.create("urn:test:parsed"), new TurtleDocumentFormat(), null));
    Set<String> expected = normalized(parsed);
    manager.removeOntology(parsed);
    Graph g = Graphs.newGraph();
    RDFParser.fromString(ONTOLOGY, Lang.TURTLE).parse(g);
    OWLOntology bridged = OntologyBridge.toOntology(manager, g, Collections.emptyIterator());
    Set<String> actual = normalized(bridged);
    assertTrue(expected.size() > 30, "the document has many axioms: " + expected.size());
    Set<String> missing = new TreeSet<>(expected);
    missing.removeAll(actual);
    Set<String> extra = new TreeSet<>(actual);
    extra.removeAll(expected);
    assertEquals(Set.of(), missing, () -> "extra: " + extra);
    assertEquals(Set.of(), extra);
    assertEquals(parsed.getOntologyID().getOntologyIRI(), bridged.getOntologyID().getOntologyIRI());
  }

  /** The axioms as text, anonymous individuals' generated ids left out (each load numbers its own). */
  private static Set<String> normalized(OWLOntology o) {
    return o.axioms().map(a -> a.toString().replaceAll("_:genid[0-9]+", "_:b")).collect(Collectors.toCollection(TreeSet::new));
  }

  @Test
  void anEmptyGraphIsAnEmptyOntologyAndSeveralBridgesShareAManager() {
    OWLOntologyManager manager = OfflineOwlApi.manager();
    OWLOntology first = OntologyBridge.toOntology(manager, Graphs.newGraph(), Collections.emptyIterator());
    OWLOntology second = OntologyBridge.toOntology(manager, Graphs.newGraph(), Collections.emptyIterator());
    assertEquals(0, first.getAxiomCount());
    assertEquals(0, second.getAxiomCount());
    assertEquals(2, manager.ontologies().count());
  }
}
