package org.pddls.reasoning.owl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphMemFactory;
import org.apache.jena.graph.Triple;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.kb.KnowledgeBase;

class StackingInferenceTest {

  private static KnowledgeBase kb;
  private static OwlInferences owl;

  @BeforeAll
  static void prepare() {
    kb = KnowledgeBase.builder().add(Stacking.ontology()).build(ErrorHandler.silent());
    owl = OwlReasoner.create(ReasonerSettings.DEFAULT).prepare(kb, d -> {
      throw new AssertionError("no warning expected: " + d);
    });
  }

  @Test
  void nothingCanBeOnTopOfThePyramid() {
    Graph g = owl.inferred();
    assertTrue(g.contains(Stacking.cannot("book", "pyramid")));
    assertTrue(g.contains(Stacking.cannot("box", "pyramid")));
    assertTrue(g.contains(Stacking.cannot("pyramid", "pyramid")));
    assertFalse(g.contains(Stacking.cannot("book", "box")));
    assertFalse(g.contains(Stacking.cannot("pyramid", "book")));
  }

  @Test
  void thePyramidIsSharpHeaded() {
    assertTrue(owl.inferred().contains(Stacking.type("pyramid", "SharpHeadObject")));
    assertFalse(owl.inferred().contains(Stacking.type("book", "SharpHeadObject")));
  }

  @Test
  void onlyInferredTriplesAreReturned() {
    owl.inferred().find().forEachRemaining(t -> assertFalse(kb.graph().contains(t), t::toString));
    assertTrue(owl.inferred().contains(
        Triple.create(Stacking.iri("Pyramid"), org.apache.jena.vocabulary.RDFS.subClassOf.asNode(), Stacking.iri("Object"))));
  }

  @Test
  void aProblemsFactsAreReasonedWithWithoutReclassifying() {
    Graph facts = GraphMemFactory.createGraphMem2Basic();
    facts.add(Stacking.type("cone", "Pyramid"));
    Graph g = owl.infer(facts, List.of(Stacking.ST + "book", Stacking.ST + "cone"));
    assertTrue(g.contains(Stacking.cannot("book", "cone")));
    assertTrue(g.contains(Stacking.type("cone", "SharpHeadObject")));
    assertFalse(g.contains(Stacking.cannot("book", "pyramid")), "pyramid was not asked for");
    Graph again = owl.infer(GraphMemFactory.createGraphMem2Basic(), List.of(Stacking.ST + "book", Stacking.ST + "cone"));
    assertFalse(again.contains(Stacking.cannot("book", "cone")), "the facts of the previous call do not stay");
  }

  @Test
  void materializeIsThePipelinesFunction() {
    Graph data = GraphMemFactory.createGraphMem2Basic();
    kb.graph().find().forEachRemaining(data::add);
    data.add(Stacking.type("cone", "Pyramid"));
    Graph g = owl.materialize(data);
    assertTrue(g.contains(Stacking.cannot("book", "cone")));
    assertTrue(g.contains(Stacking.cannot("cone", "pyramid")));
    assertFalse(g.contains(Stacking.type("cone", "Pyramid")), "asserted, so not returned");
    assertEquals(List.of(), List.copyOf(kb.sourcesOf(Stacking.type("cone", "Pyramid"))));
  }
}
