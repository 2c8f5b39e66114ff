package org.pddls.reasoning.cp;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.pddls.reasoning.cp.TestKnowledge.iri;

import java.util.List;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;

/** Each rule form establishes what it should, for the arities it serves. */
class RuleFormsTest {

  private static final String DATA = """
      @prefix ex: <urn:ex:> .
      @prefix pddls: <uri:pddls#> .
      ex:a ex:near ex:b . ex:b ex:near ex:c .
      """;

  private static List<List<Node>> facts(String rules, PredicateSignature signature) {
    Graph data = TestKnowledge.turtle(DATA + rules);
    return ConditionalPredicates.create().evaluate(data, List.of(signature), ErrorHandler.silent())
        .factsOf(signature.iri()).stream().map(EstablishedFact::arguments).toList();
  }

  @Test
  void selectGivesNaryFactsInArgumentOrder() {
    assertEquals(List.of(List.of(iri("urn:ex:c"), iri("urn:ex:b"), iri("urn:ex:a"))), facts("""
        ex:p3 pddls:establishedWith "SELECT ?z ?y ?x WHERE { ?x <urn:ex:near> ?y . ?y <urn:ex:near> ?z }"@sparql .
        """, PredicateSignature.of("urn:ex:p3", 3)));
  }

  @Test
  void askGivesTheZeroAryFactWhenTrue() {
    assertEquals(List.of(List.of()), facts("""
        ex:p0 pddls:establishedWith "ASK { <urn:ex:a> <urn:ex:near> ?x }"@sparql .
        """, PredicateSignature.of("urn:ex:p0", 0)));
    assertEquals(List.of(), facts("""
        ex:p0 pddls:establishedWith "ASK { <urn:ex:c> <urn:ex:near> ?x }"@sparql .
        """, PredicateSignature.of("urn:ex:p0", 0)));
  }

  @Test
  void constructKeepsOnlyTheTriplesOfThePredicateAndTypedLiteralsAreRules() {
    assertEquals(List.of(List.of(iri("urn:ex:b"), iri("urn:ex:a"))), facts("""
        ex:p2 pddls:establishedWith "CONSTRUCT { ?y <urn:ex:p2> ?x . ?y <urn:ex:other> ?x } WHERE { ?x <urn:ex:near> ?y FILTER (?x = <urn:ex:a>) }"^^pddls:sparql .
        """, PredicateSignature.of("urn:ex:p2", 2)));
  }

  @Test
  void selectGivesTheArityWhenTheCallerDoesNot() {
    assertEquals(2, facts("""
        ex:p1 pddls:establishedWith "SELECT ?x WHERE { ?x <urn:ex:near> ?y }"@sparql .
        """, PredicateSignature.unknownArity("urn:ex:p1")).size());
  }

  @Test
  void untaggedLiteralIsNotARule() {
    List<Diagnostic> seen = new java.util.ArrayList<>();
    Graph data = TestKnowledge.turtle(DATA + "ex:p pddls:establishedWith \"SELECT ?x WHERE {?x ?p ?o}\"@en .");
    assertEquals(List.of(), ConditionalPredicates.create().discover(data, seen::add));
    assertEquals("cp-not-a-rule", seen.get(0).code());
  }

  @Test
  void shaclRulesChainInOrderWithConditions() {
    Graph data = TestKnowledge.load(TestKnowledge.resource("cp/chained-rules.ttl"));
    CpResult r = ConditionalPredicates.create()
        .evaluate(data, List.of(PredicateSignature.of("urn:ex:reaches", 2)), ErrorHandler.silent());
    assertEquals(List.of(List.of(iri("urn:ex:a"), iri("urn:ex:b"))),
        r.facts().stream().map(EstablishedFact::arguments).toList());
    assertEquals("urn:ex:ReachShape", r.facts().get(0).rule().id());
    assertEquals("cp-foreign-triples", r.warnings().get(0).code(), "ex:candidate triples are not established");
    assertEquals(false, data.contains(iri("urn:ex:a"), iri("urn:ex:candidate"), Node.ANY),
        "the data graph is unchanged");
  }

  @Test
  void shaclRuleCallingServiceIsRefused() {
    Graph data = TestKnowledge.load(TestKnowledge.resource("cp/service-rule.ttl"));
    CpException e = assertThrows(CpException.class, () -> ConditionalPredicates.create()
        .evaluate(data, List.of(PredicateSignature.of("urn:ex:reaches", 2)), ErrorHandler.silent()));
    assertEquals("cp-service-refused", e.errors().get(0).code());
  }

  @Test
  void pairShapeWithoutCandidatesWarns() {
    Graph data = TestKnowledge.turtle(DATA + """
        @prefix sh: <http://www.w3.org/ns/shacl#> .
        ex:p pddls:establishedWith ex:Pair . ex:Pair a sh:NodeShape ; sh:property [ sh:path <uri:pddl#param1> ; sh:minCount 1 ] .
        """);
    CpResult r = ConditionalPredicates.create()
        .evaluate(data, List.of(PredicateSignature.of("urn:ex:p", 2)), ErrorHandler.silent());
    assertEquals(List.of(), r.facts());
    assertEquals("cp-pair-no-candidates", r.warnings().get(0).code());
  }
}
