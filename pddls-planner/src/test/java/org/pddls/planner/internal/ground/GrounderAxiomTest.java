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

  @Test
  void aRuleWhoseBodyWouldBlowUpInDnfDerivesItsDisjunctionsAsAxiomsToo() {
    // forall over ten objects of a two-way disjunction: 2^10 clauses, more than the DNF limit.
    String domain = "(define (domain d) (:requirements :adl :derived-predicates)"
        + " (:predicates (a ?i) (b ?i) (ready) (done))"
        + " (:derived (ready) (forall (?i) (or (a ?i) (b ?i))))"
        + " (:action flip :parameters (?i) :precondition (a ?i) :effect (and (not (a ?i)) (b ?i)))"
        + " (:action finish :parameters () :precondition (ready) :effect (done)))";
    String problem = "(define (problem p) (:domain d) (:objects i0 i1 i2 i3 i4 i5 i6 i7 i8 i9)"
        + " (:init (a i0) (a i1) (a i2) (a i3) (a i4) (a i5) (a i6) (a i7) (a i8) (a i9)) (:goal (done)))";
    GroundTask t = Pddl.ground(domain, problem).task();
    assertTrue(t.actions().stream().noneMatch(a -> a.auxiliary()), "no pddls-derive actions: " + TaskText.actions(t));
    List<String> axioms = axioms(t);
    // One derived fact per disjunction, in layer 0 like (ready), which requires them all.
    assertTrue(axioms.contains("0 (pddls-holds-0) <- (a i0)") && axioms.contains("0 (pddls-holds-0) <- (b i0)"),
        axioms.toString());
    assertTrue(axioms.stream().anyMatch(a -> a.startsWith("0 (ready) <- (pddls-holds-0) (pddls-holds-1)")),
        axioms.toString());
  }
}
