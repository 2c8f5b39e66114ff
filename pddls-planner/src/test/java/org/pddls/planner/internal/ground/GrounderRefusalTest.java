package org.pddls.planner.internal.ground;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.planner.PlanningException;
import org.pddls.planner.UnsupportedFeatureException;

/** What the grounder refuses, one line each: the feature named, a planner suggested, never a raw exception. */
class GrounderRefusalTest {

  static final String PROBLEM = "(define (problem p) (:domain d) (:objects a) (:init (p a)) (:goal (p a)) %s)";

  @ParameterizedTest(name = "{0}")
  @CsvSource(delimiter = '|', value = {
      ":durative-actions       | (:durative-action m :parameters (?x) :duration (= ?duration 1) :condition (at start (p ?x)) :effect (at end (q ?x))) | ",
      ":preferences            | (:action m :parameters (?x) :precondition (preference pr (p ?x)) :effect (q ?x)) | ",
      ":timed-initial-literals | (:action m :parameters (?x) :precondition (p ?x) :effect (q ?x))          | (:init (p a) (at 10 (q a)))",
      ":constraints            | (:action m :parameters (?x) :precondition (p ?x) :effect (q ?x))          | (:constraints (always (p a)))",
      ":object-fluents         | (:functions (loc ?x) - object) (:action m :parameters (?x) :precondition (p ?x) :effect (q ?x)) | ",
  })
  void unsupportedFeaturesAreRefusedByName(String feature, String structure, String problemPart) {
    String domain = "(define (domain d) (:requirements :adl) (:predicates (p ?x) (q ?x)) " + structure + ")";
    String problem = problemPart == null
        ? String.format(PROBLEM, "")
        : "(define (problem p) (:domain d) (:objects a) " + problemPart + " (:goal (p a)))";
    UnsupportedFeatureException e = assertThrows(UnsupportedFeatureException.class,
        () -> Grounder.ground(Pddl.domain(domain), Pddl.problem(problem)));
    assertEquals(feature, e.feature());
    assertTrue(e.getMessage().contains("--planner"), e.getMessage());
  }

  @ParameterizedTest(name = "{0}")
  @CsvSource(delimiter = '|', value = {
      "undeclared object in the goal   | (:action m :parameters (?x) :precondition (p ?x) :effect (q ?x)) | (q nobody) | undeclared object",
      "free variable in a precondition | (:action m :parameters (?x) :precondition (p ?y) :effect (q ?x)) | (q a)      | '?y'",
      "wrong arity                     | (:action m :parameters (?x) :precondition (p ?x ?x) :effect (q ?x)) | (q a)    | arguments",
  })
  void badInputIsAPlanningExceptionWithAClearMessage(String what, String action, String goal, String expected) {
    String domain = "(define (domain d) (:predicates (p ?x) (q ?x)) " + action + ")";
    String problem = "(define (problem p) (:domain d) (:objects a) (:init (p a)) (:goal " + goal + "))";
    PlanningException e = assertThrows(PlanningException.class,
        () -> Grounder.ground(Pddl.domain(domain), Pddl.problem(problem)));
    assertTrue(e.getMessage().contains(expected), e.getMessage());
  }
}
