package org.pddls.reasoning.owl.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.Set;
import java.util.function.Supplier;
import java.util.stream.Collectors;
import java.util.stream.IntStream;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.OWL2;
import org.apache.jena.vocabulary.RDF;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.CallDeadline;
import org.pddls.core.diag.Deadline;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.kb.internal.Graphs;
import org.pddls.reasoning.kb.internal.OfflineOwlApi;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.pddls.reasoning.owl.ReasoningTimeoutException;
import org.semanticweb.owlapi.model.IRI;
import org.semanticweb.owlapi.model.OWLAxiom;
import org.semanticweb.owlapi.model.OWLDataFactory;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyManager;
import org.semanticweb.owlapi.reasoner.ReasonerInterruptedException;

/**
 * A call's facts reach HermiT through work in proportion to them: their axioms (built directly, or by the OWL
 * API's RDF mapping for anything but plain ABox triples) and the ontology's change. A call whose deadline
 * passes before that work is done ends in the timeout error; whatever part of its change landed is known to
 * the reasoner, and the next call replaces it with its own facts, answering as if the timed-out call had never
 * been made. How far a timed-out call got depends on the machine's speed, so no test here counts on it.
 */
class WarmReasonerDeadlineTest {

  private static final String EX = "http://e.org/";
  private static final int MANY = 200_000;

  private static final String KNOWLEDGE = """
      @prefix ex: <http://e.org/> . @prefix owl: <http://www.w3.org/2002/07/owl#> .
      @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
      ex:K a owl:Class ; rdfs:subClassOf ex:L . ex:L a owl:Class .
      ex:p a owl:ObjectProperty .
      ex:L rdfs:subClassOf [ a owl:Restriction ; owl:onProperty ex:p ; owl:someValuesFrom owl:Thing ] .
      """;

  private static WarmReasoner warm() {
    KnowledgeBase kb = KnowledgeBase.builder().add("base.ttl", KNOWLEDGE, KnowledgeFormat.TURTLE, null)
        .build(ErrorHandler.silent());
    return WarmReasoner.prepare(kb, ReasonerSettings.builder().checkProfile(false).build(), ErrorHandler.silent());
  }

  private static Node iri(String local) {
    return NodeFactory.createURI(EX + local);
  }

  private static Graph manyFacts() {
    Graph facts = Graphs.newGraph();
    for (int i = 0; i < MANY; i++) {
      facts.add(Triple.create(iri("j" + i), RDF.type.asNode(), iri("K")));
    }
    return facts;
  }

  /** {@code [] a owl:AllDifferent ; owl:members ( ex:i0 ... )}: one axiom, a long list to map to it. */
  private static Graph longList() {
    Graph facts = Graphs.newGraph();
    Node all = NodeFactory.createBlankNode();
    Node cell = NodeFactory.createBlankNode();
    facts.add(Triple.create(all, RDF.type.asNode(), OWL2.AllDifferent.asNode()));
    facts.add(Triple.create(all, OWL2.members.asNode(), cell));
    for (int i = 0; i < MANY; i++) {
      Node next = i == MANY - 1 ? RDF.nil.asNode() : NodeFactory.createBlankNode();
      facts.add(Triple.create(cell, RDF.first.asNode(), iri("i" + i)));
      facts.add(Triple.create(cell, RDF.rest.asNode(), next));
      cell = next;
    }
    return facts;
  }

  @Test
  void readingManyFactsStopsAtTheDeadline() {
    WarmReasoner warm = warm();
    Graph facts = manyFacts();
    assertTimesOutAndLeavesNoTrace(warm, Duration.ofMillis(1), () -> warm.materialize(facts));
  }

  // infer() pushes its facts as they are (no inert facts to drop): the time goes to their axioms and the change.
  @Test
  void manyFactsPastTheDeadlineLeaveNoTrace() {
    WarmReasoner warm = warm();
    Graph facts = manyFacts();
    assertTimesOutAndLeavesNoTrace(warm, Duration.ofSeconds(5), () -> warm.infer(facts, null, null));
  }

  @Test
  void aLongListInTheFactsStopsInTheMappingToOwl() {
    WarmReasoner warm = warm();
    Graph facts = longList();
    assertTimesOutAndLeavesNoTrace(warm, Duration.ofSeconds(1), () -> warm.infer(facts, null, null));
  }

  /**
   * Whatever step the deadline finds the call in, the error is the timeout, and what the ontology holds beyond
   * its base is a part of the call's facts (none, some or all, by the machine's speed), never anything else;
   * the next call, with time enough, holds its own facts alone and is answered over the base and them.
   */
  private static void assertTimesOutAndLeavesNoTrace(WarmReasoner warm, Duration deadline, Supplier<Graph> call) {
    ReasoningTimeoutException e = assertThrows(ReasoningTimeoutException.class,
        () -> CallDeadline.within(Deadline.after(deadline), call));
    assertEquals("reasoning-timeout", e.errors().get(0).code());
    for (OWLAxiom held : warm.heldExtra()) {
      assertTrue(held.toString().contains(EX + "j") || held.toString().contains(EX + "i"),
          () -> "held beyond the base after the timeout, not one of the call's facts: " + held);
    }

    Graph one = Graphs.newGraph();
    one.add(Triple.create(iri("a"), RDF.type.asNode(), iri("K")));
    Graph inferred = warm.materialize(one);
    assertTrue(inferred.contains(iri("a"), RDF.type.asNode(), iri("L")), () -> "after the timeout: " + inferred);
    assertFalse(inferred.contains(iri("j0"), RDF.type.asNode(), iri("L")), () -> "the timed-out call's fact answered");
    assertEquals(Set.of("ClassAssertion(<http://e.org/K> <http://e.org/a>)"),
        warm.heldExtra().stream().map(Object::toString).collect(Collectors.toSet()),
        "held beyond the base after the next call");
  }

  @Test
  void anInterruptedChangeStopsBetweenStepsAndKnowsWhatItHolds() throws Exception {
    OWLOntologyManager manager = OfflineOwlApi.manager();
    OWLOntology ontology = manager.createOntology();
    OWLDataFactory df = manager.getOWLDataFactory();
    Set<OWLAxiom> wanted = IntStream.range(0, 10 * ExtraAxioms.STEP)
        .mapToObj(i -> (OWLAxiom) df.getOWLClassAssertionAxiom(df.getOWLClass(IRI.create(EX + "K")),
            df.getOWLNamedIndividual(IRI.create(EX + "j" + i))))
        .collect(Collectors.toSet());
    ExtraAxioms extra = new ExtraAxioms(manager, ontology);

    Thread.currentThread().interrupt();
    try {
      assertThrows(ReasonerInterruptedException.class, () -> extra.change(wanted));
    } finally {
      Thread.interrupted();
    }
    assertEquals(ontology.getAxiomCount(), extra.held().size(), "what the ontology holds and what is known differ");
    assertTrue(extra.held().size() < wanted.size(), "the change ran to its end");

    extra.change(wanted);
    assertEquals(wanted, extra.held());
    assertEquals(wanted, ontology.axioms().collect(Collectors.toSet()));
  }
}
