package org.pddls.resolver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.pddls.resolver.Inputs.added;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.pddls.reasoning.pipeline.Provenance;

/**
 * 0-ary and n-ary bound predicates, which have no RDF reading, get their facts from conditional
 * predicates: an ASK rule for a 0-ary one, a SELECT of one variable per argument for an n-ary one.
 */
class OtherAritiesTest {

  private static final String KNOWLEDGE = """
      @prefix ex: <urn:ex:> . @prefix pddls: <uri:pddls#> .
      ex:a ex:near ex:b . ex:b ex:near ex:c .
      ex:path3 pddls:establishedWith "SELECT ?x ?y ?z WHERE { ?x ex:near ?y . ?y ex:near ?z }"@sparql .
      ex:connected pddls:establishedWith "ASK { ?x ex:near ?y }"@sparql .
      ex:isolated pddls:establishedWith "ASK { ?x ex:near ex:a }"@sparql .
      """.replace("ex:near ", "<urn:ex:near> ").replace("ex:a }", "<urn:ex:a> }");

  private static final String DOMAIN = """
      (define (domain route) (:requirements :strips :semantics)
        (:context ex - urn:ex: path3 - ex:path3 connected - ex:connected isolated - ex:isolated)
        (:predicates (path3 ?x ?y ?z) (connected) (isolated) (visited ?x))
        (:action go :parameters (?x ?y ?z) :precondition (and (connected) (path3 ?x ?y ?z)) :effect (visited ?z)))
      """;

  private static Resolution resolve(String init) {
    Resolver resolver = Inputs.resolver(Inputs.turtle(KNOWLEDGE));
    return resolver.resolve(List.of(Inputs.domain("route.pddls", DOMAIN)), Inputs.problem("p.pddls", """
        (define (problem p) (:domain route)
          (:context ex - urn:ex: a - ex:a b - ex:b c - ex:c)
          (:objects a b c) (:init %s) (:goal (visited c)))
        """.formatted(init)), null);
  }

  @Test
  void askEstablishesZeroAryAndSelectEstablishesTernaryFacts() throws Exception {
    Resolution r = resolve("");
    assertEquals(List.of("(connected)", "(path3 a b c)"), added(r));
    assertEquals(List.of("urn:ex:a", "urn:ex:b", "urn:ex:c"), r.addedFacts().get(1).argumentIris());
    assertEquals(Provenance.Established.class, r.addedFacts().get(0).provenance().getClass());
    Inputs.assertPlainAndValid(r);
  }

  @Test
  void aFactTheProblemStatesIsNotAddedAgain() {
    assertEquals(List.of("(path3 a b c)"), added(resolve("(connected)")));
  }
}
