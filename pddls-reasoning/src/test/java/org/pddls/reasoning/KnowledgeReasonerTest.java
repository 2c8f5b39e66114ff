package org.pddls.reasoning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Map;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.RDF;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.ParserSettings;
import org.pddls.core.parser.PddlParser;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.context.NameKey;
import org.pddls.jena.context.SymbolKind;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.owl.Entailment;
import org.pddls.reasoning.pipeline.Provenance;

/** The facade: a problem's facts asserted, OWL → CP → OWL, every triple with its provenance. */
class KnowledgeReasonerTest {

  private static final String KB = """
      @prefix : <urn:ex:> . @prefix owl: <http://www.w3.org/2002/07/owl#> .
      @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
      :Peg a owl:Class ; rdfs:subClassOf :Thing . :Thing a owl:Class .
      :fits a owl:ObjectProperty . :near a owl:ObjectProperty .
      :fits <uri:pddls#establishedWith> "SELECT ?a ?b WHERE { ?a a <urn:ex:Thing> . ?a <urn:ex:near> ?b }"@sparql .
      """;

  private static LinkedNames names() {
    return LinkedNames.of(Map.of(
        new NameKey(SymbolKind.TYPE, "peg"), "urn:ex:Peg",
        new NameKey(SymbolKind.PREDICATE, "near"), "urn:ex:near",
        new NameKey(SymbolKind.PREDICATE, "fits"), "urn:ex:fits",
        new NameKey(SymbolKind.OBJECT, "p1"), "urn:ex:p1",
        new NameKey(SymbolKind.OBJECT, "h1"), "urn:ex:h1"), null);
  }

  @Test
  void reasonsOverTheKnowledgeAndTheProblem() {
    PddlParser parser = PddlParser.create(ParserSettings.DEFAULT);
    Domain domain = parser.parseDomain("(define (domain d) (:types peg - object)"
        + " (:predicates (near ?a ?b) (fits ?a ?b)))", "d.pddl", ErrorHandler.silent());
    Problem problem = parser.parseProblem("(define (problem p) (:domain d) (:objects p1 - peg h1)"
        + " (:init (near p1 h1)) (:goal (fits p1 h1)))", "p.pddl", ErrorHandler.silent());
    KnowledgeBase kb = KnowledgeBase.builder().add("kb.ttl", KB, KnowledgeFormat.TURTLE, null)
        .build(ErrorHandler.silent());
    KnowledgeReasoner reasoner = KnowledgeReasoner.builder().knowledge(kb).build(ErrorHandler.silent());
    assertTrue(reasoner.hasRules());

    ReasoningResult r = reasoner.reason(ReasoningRequest.builder()
        .problem(domain, problem, names(), "p.pddl").focusOnProblem().build(), ErrorHandler.silent());

    Triple fits = Triple.create(NodeFactory.createURI("urn:ex:p1"), NodeFactory.createURI("urn:ex:fits"),
        NodeFactory.createURI("urn:ex:h1"));
    Triple thing = Triple.create(NodeFactory.createURI("urn:ex:p1"), RDF.type.asNode(),
        NodeFactory.createURI("urn:ex:Thing"));
    Triple near = Triple.create(NodeFactory.createURI("urn:ex:p1"), NodeFactory.createURI("urn:ex:near"),
        NodeFactory.createURI("urn:ex:h1"));
    assertEquals(new Provenance.Asserted(java.util.List.of("p.pddl")), r.provenanceOf(near).orElseThrow());
    assertTrue(r.provenanceOf(thing).orElseThrow() instanceof Provenance.Inferred, r.provenanceOf(thing)::toString);
    assertTrue(r.provenanceOf(fits).orElseThrow() instanceof Provenance.Established, r.provenanceOf(fits)::toString);
    assertEquals(1, r.facts().size());
    assertEquals(Entailment.ENTAILED, r.entailment(thing));

    // A second run starts from the knowledge alone.
    ReasoningResult alone = reasoner.reason(ReasoningRequest.knowledgeOnly(), ErrorHandler.silent());
    assertTrue(alone.provenanceOf(near).isEmpty());
    assertEquals(0, alone.facts().size());
  }
}
