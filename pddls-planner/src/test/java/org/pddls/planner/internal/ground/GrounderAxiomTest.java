package org.pddls.planner.internal.ground;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.pddls.planner.UnsupportedFeatureException;
import org.pddls.planner.internal.task.GroundAxiom;
import org.pddls.planner.internal.task.GroundTask;

/** Rules of derived predicates ground into layered axioms, normalized as preconditions are. */
class GrounderAxiomTest {

  static final String DOMAIN = "(define (domain d) (:requirements :adl :derived-predicates)"
      + " (:predicates (edge ?a ?b) (blocked ?a) (reach ?a ?b) (free ?a) (isolated ?a) (at ?a))"
      + " (:derived (reach ?a ?b) (or (edge ?a ?b) (exists (?c) (and (edge ?a ?c) (reach ?c ?b)))))"
      + " (:derived (free ?a) (not (blocked ?a)))"
      + " (:derived (isolated ?a) (not (exists (?b) (reach ?a ?b))))"
      + " (:action go :parameters (?a ?b) :precondition (and (at ?a) (reach ?a ?b) (free ?b))"
      + "   :effect (and (not (at ?a)) (at ?b)))"
      + " (:action block :parameters (?a) :precondition (at ?a) :effect (blocked ?a)))";

  static final String PROBLEM = "(define (problem p) (:domain d) (:objects x y z)"
      + " (:init (at x) (edge x y) (edge y z) (blocked z)) (:goal (isolated z)))";

  static List<String> axioms(GroundTask t) {
    return t.axioms().stream()
        .map(a -> a.layer() + " " + t.facts().get(a.head()) + " <-" + TaskText.condition(t, a.condition()))
        .sorted().toList();
  }

  @Test
  void eachRuleGroundsToAxiomsInItsStratum() {
    GroundTask t = Pddl.ground(DOMAIN, PROBLEM).task();
    // edge is static: folded away; reach's recursion is in layer 0, its negation one layer up.
    assertEquals(List.of(
        "0 (free x) <- !(blocked x)",
        "0 (free y) <- !(blocked y)",
        "0 (free z) <- !(blocked z)",
        "0 (reach x y) <-",
        "0 (reach x z) <- (reach y z)",
        "0 (reach y z) <-",
        "1 (isolated x) <- !(reach x y) !(reach x z)",
        "1 (isolated y) <- !(reach y z)",
        "1 (isolated z) <-"), axioms(t));
    for (GroundAxiom axiom : t.axioms()) {
      assertTrue(!t.initialFacts().get(axiom.head()), "derived facts are computed, not initial");
    }
  }

  @Test
  void rulesWithACycleThroughNegationAreRefusedNamingTheRule() {
    String domain = "(define (domain d) (:requirements :adl :derived-predicates) (:predicates (p) (q) (r))"
        + " (:derived (p) (not (q))) (:derived (q) (and (r) (not (p)))))";
    UnsupportedFeatureException e = assertThrows(UnsupportedFeatureException.class,
        () -> Pddl.ground(domain, "(define (problem x) (:domain d) (:init (r)) (:goal (p)))"));
    assertEquals(":derived-predicates", e.feature());
    assertTrue(e.getMessage().contains("not stratified") && e.getMessage().contains("depends on its own negation"),
        e.getMessage());
  }
}
