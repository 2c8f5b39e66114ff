package org.pddls.reasoning.cp;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.pddls.reasoning.cp.TestKnowledge.demo2;

import java.util.List;
import java.util.Set;
import java.util.stream.Collectors;
import org.apache.jena.graph.Graph;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;

/** IBM's demo2 knowledge, unchanged: its SPARQL rule, and its rule naming a misspelt shape. */
class PeerDemo2Test {

  @Test
  void establishesExactlyIbmsTwoFactsAndWarnsAboutTheMisspeltShape() {
    Graph data = TestKnowledge.load(TestKnowledge.peer("hole_onto.ttl"), TestKnowledge.peer("objects.ttl"));
    List<Diagnostic> seen = new java.util.ArrayList<>();
    CpResult result = ConditionalPredicates.create()
        .evaluate(data, List.of(PredicateSignature.of(TestKnowledge.INSERTABLE, 2)), seen::add);

    Set<List<?>> facts = result.facts().stream().map(EstablishedFact::arguments).collect(Collectors.toSet());
    assertEquals(Set.of(
        List.of(demo2("TriangularPillar_2"), demo2("TriangularHole_5")),
        List.of(demo2("CylindricalPillar_1"), demo2("CylindricalHole_4"))), facts);
    assertEquals(1, result.warnings().size(), () -> result.warnings().toString());
    Diagnostic w = result.warnings().get(0);
    assertEquals("cp-missing-shape", w.code());
    assertEquals(true, w.message().contains("<uri:cril/shapes#InsertableConstraint>"), w.message());
    assertEquals(true, w.hint().contains("InsertableConstaint"), w.hint());
    assertEquals(seen, result.warnings(), "warnings also go to the caller's handler");
  }

  @Test
  void sameFactsOverOwlInferredTriples() {
    Graph data = TestKnowledge.load(TestKnowledge.peer("hole_onto.ttl"), TestKnowledge.peer("objects.ttl"));
    Graph all = org.pddls.reasoning.pipeline.internal.Materializers.jenaOwlMicro().infer(data);
    org.apache.jena.graph.GraphUtil.addInto(all, data);
    CpResult result = ConditionalPredicates.create()
        .evaluate(all, List.of(PredicateSignature.of(TestKnowledge.INSERTABLE, 2)), ErrorHandler.silent());
    assertEquals(2, result.facts().size(), result.facts().toString());
  }
}
