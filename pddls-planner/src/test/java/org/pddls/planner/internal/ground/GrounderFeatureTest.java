package org.pddls.planner.internal.ground;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.pddls.planner.internal.task.GroundTask;
import org.pddls.planner.internal.task.NumericExpr;

/** One small inline domain per feature, with the ground facts, actions and conditions expected. */
class GrounderFeatureTest {

  static String domain(String requirements, String types, String predicates, String functions, String actions) {
    return "(define (domain d) (:requirements " + requirements + ")"
        + (types.isEmpty() ? "" : " (:types " + types + ")")
        + " (:predicates " + predicates + ")"
        + (functions.isEmpty() ? "" : " (:functions " + functions + ")")
        + " " + actions + ")";
  }

  static String problem(String objects, String init, String goal, String extra) {
    return "(define (problem p) (:domain d) (:objects " + objects + ") (:init " + init + ") (:goal " + goal + ")"
        + extra + ")";
  }

  static List<String> actions(GroundTask t) {
    return TaskText.actions(t);
  }

  static GroundTask task(String domain, String problem) {
    return Pddl.ground(domain, problem).task();
  }

  @Test
  void typeHierarchyAndEitherRestrictParameters() {
    String d = domain(":typing", "truck van - vehicle vehicle place - object bike",
        "(at ?v - object ?p - place)", "",
        "(:action drive :parameters (?v - vehicle ?a ?b - place) :precondition (at ?v ?a)"
            + " :effect (and (not (at ?v ?a)) (at ?v ?b)))"
            + "(:action ride :parameters (?v - (either bike van) ?a ?b - place) :precondition (at ?v ?a)"
            + " :effect (and (not (at ?v ?a)) (at ?v ?b)))");
    String p = problem("t - truck v - van k - bike x y - place", "(at t x) (at v x) (at k x)", "(at t y)", "");
    List<String> actions = TaskText.actions(task(d, p));
    assertTrue(actions.contains("drive t x y: (at t x) -> -(at t x) +(at t y)"), actions.toString());
    assertTrue(actions.contains("drive v x y: (at v x) -> -(at v x) +(at v y)"), actions.toString());
    assertFalse(actions.stream().anyMatch(a -> a.startsWith("drive k")), "a bike is no vehicle");
    assertTrue(actions.contains("ride k x y: (at k x) -> -(at k x) +(at k y)"));
    assertTrue(actions.contains("ride v y x: (at v y) -> -(at v y) +(at v x)"));
    assertFalse(actions.stream().anyMatch(a -> a.startsWith("ride t")), "either excludes trucks");
  }

  @Test
  void untypedObjectsAndConstantsAreObjects() {
    String d = "(define (domain d) (:constants home) (:predicates (at ?x) (loc ?x))"
        + " (:action go :parameters (?x) :precondition (and (loc ?x) (at home)) :effect (and (at ?x) (not (at home)))))";
    String p = "(define (problem p) (:domain d) (:objects a b) (:init (at home) (loc a) (loc b)) (:goal (at b)))";
    assertEquals(List.of("go a: (at home) -> -(at home) +(at a)", "go b: (at home) -> -(at home) +(at b)"),
        TaskText.actions(task(d, p)));
  }

  @Test
  void staticPredicatesAreEvaluatedAndRemoved() {
    String d = domain(":typing", "place", "(road ?a ?b - place) (at ?a - place)", "",
        "(:action move :parameters (?a ?b - place) :precondition (and (at ?a) (road ?a ?b))"
            + " :effect (and (not (at ?a)) (at ?b)))");
    GroundTask t = task(d, problem("x y z - place", "(at x) (road x y) (road y z)", "(at z)", ""));
    assertEquals(List.of("(at x)", "(at y)", "(at z)"), t.facts());
    assertEquals(List.of("move x y: (at x) -> -(at x) +(at y)", "move y z: (at y) -> -(at y) +(at z)"),
        TaskText.actions(t));
  }

  @Test
  void relaxedUnreachableActionsAndFactsAreLeftOut() {
    String d = domain(":strips", "", "(at ?a) (road ?a ?b)", "",
        "(:action move :parameters (?a ?b) :precondition (and (at ?a) (road ?a ?b))"
            + " :effect (and (not (at ?a)) (at ?b)))");
    GroundTask t = task(d, problem("x y z w", "(at x) (road x y) (road z w)", "(at y)", ""));
    assertEquals(List.of("(at x)", "(at y)"), t.facts());
    assertEquals(List.of("move x y: (at x) -> -(at x) +(at y)"), TaskText.actions(t));
  }

  @Test
  void equalityAndNegativePreconditions() {
    String d = domain(":strips :equality :negative-preconditions", "", "(on ?a ?b) (blocked ?a)", "",
        "(:action put :parameters (?a ?b) :precondition (and (not (= ?a ?b)) (not (blocked ?a)) (not (on ?a ?b)))"
            + " :effect (and (on ?a ?b) (blocked ?b)))");
    List<String> actions = TaskText.actions(task(d, problem("a b", "", "(on a b)", "")));
    assertEquals(List.of(
        "put a b: !(on a b) !(blocked a) -> +(on a b) +(blocked b)",
        "put b a: !(on b a) !(blocked b) -> +(on b a) +(blocked a)"), actions);
  }

  @Test
  void disjunctionSplitsIntoCopiesAndImplicationBecomesDisjunction() {
    String d = domain(":adl", "", "(p ?x) (q ?x) (done ?x) (r)", "",
        "(:action a :parameters (?x) :precondition (or (p ?x) (imply (r) (q ?x))) :effect (done ?x))"
            + "(:action mk :parameters (?x) :precondition (and) :effect (and (p ?x) (q ?x) (r)))");
    List<String> actions = TaskText.actions(task(d, problem("o", "", "(done o)", "")));
    assertTrue(actions.contains("a o: (p o) -> +(done o)"), actions.toString());
    assertTrue(actions.contains("a o: !(r) -> +(done o)"), actions.toString());
    assertTrue(actions.contains("a o: (q o) -> +(done o)"), actions.toString());
    assertEquals(4, actions.size(), actions.toString());
  }

  @Test
  void universalPreconditionsExpandOverTheirTypeAndStaticAntecedentsVanish() {
    String d = domain(":adl :typing", "item", "(needs ?i - item) (have ?i - item) (done)", "",
        "(:action finish :parameters () :precondition (forall (?i - item) (imply (needs ?i) (have ?i)))"
            + " :effect (done))"
            + "(:action get :parameters (?i - item) :precondition (not (have ?i)) :effect (have ?i))");
    GroundTask t = task(d, problem("i1 i2 i3 - item", "(needs i1) (needs i3)", "(done)", ""));
    assertTrue(TaskText.actions(t).contains("finish: (have i1) (have i3) -> +(done)"), TaskText.actions(t).toString());
  }

  @Test
  void existentialPreconditionsBecomeHiddenParameters() {
    String d = domain(":adl", "", "(link ?x ?y) (lit ?y) (on ?x)", "",
        "(:action switch :parameters (?x) :precondition (exists (?y) (and (link ?x ?y) (lit ?y))) :effect (on ?x))"
            + "(:action light :parameters (?y) :precondition (and) :effect (lit ?y))");
    GroundTask t = task(d, problem("a b c", "(link a b) (link a c)", "(on a)", ""));
    List<String> switches = TaskText.actions(t).stream().filter(s -> s.startsWith("switch")).toList();
    assertEquals(List.of("switch a: (lit b) -> +(on a)", "switch a: (lit c) -> +(on a)"), switches);
  }

  @Test
  void negatedQuantifiersAndConjunctionsArePushedInward() {
    String d = domain(":adl", "", "(bad ?x) (ok) (mark ?x)", "",
        "(:action check :parameters () :precondition (not (exists (?x) (bad ?x))) :effect (ok))"
            + "(:action spoil :parameters (?x) :precondition (not (and (mark ?x) (ok))) :effect (bad ?x))"
            + "(:action m :parameters (?x) :precondition (and) :effect (mark ?x))");
    List<String> actions = TaskText.actions(task(d, problem("a b", "", "(ok)", "")));
    assertTrue(actions.contains("check: !(bad a) !(bad b) -> +(ok)"), actions.toString());
    assertTrue(actions.contains("spoil a: !(mark a) -> +(bad a)"), actions.toString());
    assertTrue(actions.contains("spoil a: !(ok) -> +(bad a)"), actions.toString());
  }

  @Test
  void conditionalAndUniversalEffectsAreGroundedPerObject() {
    String d = domain(":adl :typing", "box place", "(in ?b - box ?p - place) (at ?p - place) (heavy ?b - box) (tired)", "",
        "(:action go :parameters (?from ?to - place) :precondition (at ?from)"
            + " :effect (and (not (at ?from)) (at ?to)"
            + "   (forall (?b - box) (when (in ?b ?from) (and (not (in ?b ?from)) (in ?b ?to)"
            + "      (when (heavy ?b) (tired)))))))");
    GroundTask t = task(d, problem("b1 b2 - box x y - place", "(at x) (in b1 x) (heavy b2) (in b2 x)", "(at y)", ""));
    assertTrue(TaskText.actions(t).contains("go x y: (at x) -> -(at x) +(at y)"
        + " [when (in b1 x): -(in b1 x) +(in b1 y)]"
        + " [when (in b2 x): -(in b2 x) +(in b2 y)]"
        + " [when (in b2 x): +(tired)]"), TaskText.actions(t).toString());
  }

  @Test
  void conditionalEffectWithDisjunctiveConditionIsSplit() {
    String d = domain(":adl", "", "(p) (q) (r)", "",
        "(:action a :parameters () :precondition (and) :effect (when (or (p) (q)) (r)))"
            + "(:action b :parameters () :precondition (and) :effect (and (p) (q)))");
    List<String> actions = TaskText.actions(task(d, problem("o", "", "(r)", "")));
    assertTrue(actions.contains("a: -> [when (p): +(r)] [when (q): +(r)]"), actions.toString());
  }

  @Test
  void goalThatIsNotAConjunctionIsReachedByAnAuxiliaryAction() {
    String d = domain(":adl", "", "(p) (q)", "",
        "(:action a :parameters () :precondition (and) :effect (p))"
            + "(:action b :parameters () :precondition (and) :effect (q))");
    GroundTask t = task(d, problem("o", "", "(or (p) (q))", ""));
    List<String> actions = TaskText.actions(t);
    assertTrue(actions.contains("*pddls-reach-goal: (p) -> +(pddls-goal-reached)"), actions.toString());
    assertTrue(actions.contains("*pddls-reach-goal: (q) -> +(pddls-goal-reached)"), actions.toString());
    assertEquals(" (pddls-goal-reached)", TaskText.condition(t, t.goal()));
  }

  @Test
  void aDisjunctionThatWouldBlowUpBecomesAnAuxiliaryFactThatFalsifyingEffectsDelete() {
    // (or (a1) (b1)) ... (or (a10) (b10)): 1024 clauses, above the split limit.
    StringBuilder preds = new StringBuilder("(g) (x)");
    StringBuilder pre = new StringBuilder("(and");
    StringBuilder make = new StringBuilder();
    for (int i = 1; i <= 10; i++) {
      preds.append(" (a").append(i).append(") (b").append(i).append(")");
      pre.append(" (or (a").append(i).append(") (b").append(i).append("))");
      make.append("(:action mk").append(i).append(" :parameters () :precondition (and) :effect (and (a").append(i)
          .append(") (b").append(i).append(")))");
    }
    pre.append(')');
    String d = domain(":adl", "", preds.toString(), "",
        "(:action fire :parameters () :precondition " + pre + " :effect (g))"
            + "(:action spoil :parameters () :precondition (and) :effect (and (not (a3)) (x)))" + make);
    GroundTask t = task(d, problem("o", "", "(g)", ""));
    List<String> actions = actions(t);
    assertTrue(actions.stream().filter(s -> s.startsWith("fire")).findFirst().orElseThrow()
        .matches("fire:( \\(pddls-holds-\\d+\\)){10} -> \\+\\(g\\)"), actions.toString());
    assertTrue(actions.contains("*pddls-derive: (a3) -> +(pddls-holds-2) cost 0"), actions.toString());
    assertTrue(actions.contains("*pddls-derive: (b3) -> +(pddls-holds-2) cost 0"), actions.toString());
    assertTrue(actions.contains("spoil: -> -(a3) -(pddls-holds-2) +(x)"), actions.toString());
    assertFalse(t.unitCost(), "auxiliary actions cost 0");
  }

  @Test
  void universalGoalExpandsToAConjunction() {
    String d = domain(":adl :typing", "ball", "(held ?b - ball)", "",
        "(:action pick :parameters (?b - ball) :precondition (and) :effect (held ?b))");
    GroundTask t = task(d, problem("b1 b2 - ball", "", "(forall (?b - ball) (held ?b))", ""));
    assertEquals(" (held b1) (held b2)", TaskText.condition(t, t.goal()));
  }

  @Test
  void numericFluentsBecomeVariablesAndStaticFunctionsConstants() {
    String d = domain(":fluents :typing", "truck", "(ok ?t - truck)",
        "(fuel ?t - truck) (capacity ?t - truck) (burn)",
        "(:action refuel :parameters (?t - truck) :precondition (not (ok ?t))"
            + " :effect (assign (fuel ?t) (capacity ?t)))"
            + "(:action drive :parameters (?t - truck) :precondition (>= (fuel ?t) (* 2 (burn)))"
            + " :effect (and (decrease (fuel ?t) (* 2 (burn))) (ok ?t)))");
    GroundTask t = task(d, problem("t1 t2 - truck",
        "(= (fuel t1) 3) (= (capacity t1) 10) (= (capacity t2) 5) (= (burn) 1.5)",
        "(and (ok t1) (> (fuel t1) 1))", ""));
    assertEquals(List.of("(fuel t1)", "(fuel t2)"), t.numericVariables());
    assertEquals(3.0, t.initialValues()[0]);
    assertTrue(Double.isNaN(t.initialValues()[1]), "undefined is NaN");
    assertTrue(actions(t).contains("drive t2: (>= (fuel t2) 3) -> +(ok t2) decrease (fuel t2) 3"));
    List<String> actions = TaskText.actions(t);
    assertTrue(actions.contains("refuel t1: !(ok t1) -> assign (fuel t1) 10"), actions.toString());
    assertTrue(actions.contains("drive t1: (>= (fuel t1) 3) -> +(ok t1) decrease (fuel t1) 3"), actions.toString());
    assertEquals(" (ok t1) (> (fuel t1) 1)", TaskText.condition(t, t.goal()));
  }

  @Test
  void scaleEffectsAndNegatedNumericEquality() {
    String d = domain(":fluents", "", "(p)", "(x)",
        "(:action up :parameters () :precondition (not (= (x) 0)) :effect (scale-up (x) 2))"
            + "(:action down :parameters () :precondition (and) :effect (scale-down (x) 2))");
    List<String> actions = TaskText.actions(task(d, problem("o", "(= (x) 1)", "(> (x) 4)", "")));
    assertTrue(actions.contains("up: (< (x) 0) -> scale_up (x) 2"), actions.toString());
    assertTrue(actions.contains("up: (> (x) 0) -> scale_up (x) 2"), actions.toString());
    assertTrue(actions.contains("down: -> scale_down (x) 2"), actions.toString());
  }

  static final String COSTS = domain(":action-costs", "", "(at ?x) (road ?a ?b)", "(total-cost) (len ?a ?b)",
      "(:action move :parameters (?a ?b) :precondition (and (at ?a) (road ?a ?b))"
          + " :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (len ?a ?b))))");
  static final String COSTS_INIT = "(at x) (road x y) (= (len x y) 7) (= (total-cost) 0)";

  @Test
  void actionCostsBecomeTheActionCostUnderTheTotalCostMetric() {
    GroundTask t = task(COSTS, problem("x y", COSTS_INIT, "(at y)", "(:metric minimize (total-cost))"));
    assertFalse(t.unitCost());
    assertEquals(List.of(), t.numericVariables());
    assertEquals(List.of("move x y: (at x) -> -(at x) +(at y) cost 7"), TaskText.actions(t));
  }

  @Test
  void withoutAMetricTheTaskHasUnitCostAndNoTotalCost() {
    GroundTask t = task(COSTS, problem("x y", COSTS_INIT, "(at y)", ""));
    assertTrue(t.unitCost());
    assertEquals(List.of(), t.numericVariables());
    assertEquals(List.of("move x y: (at x) -> -(at x) +(at y)"), TaskText.actions(t));
  }

  @Test
  void anotherMetricKeepsTotalCostAsAVariable() {
    GroundTask t = task(COSTS, problem("x y", COSTS_INIT, "(at y)", "(:metric maximize (total-cost))"));
    assertTrue(t.unitCost());
    assertEquals(List.of("(total-cost)"), t.numericVariables());
    assertEquals(List.of("move x y: (at x) -> -(at x) +(at y) increase (total-cost) 7"), TaskText.actions(t));
  }

  @Test
  void actionsWithAStaticallyFalsePreconditionAreDropped() {
    String d = domain(":adl", "", "(p ?x) (s ?x) (g)", "",
        "(:action a :parameters (?x) :precondition (and (p ?x) (not (s ?x))) :effect (g))"
            + "(:action b :parameters (?x) :precondition (and) :effect (p ?x))");
    List<String> actions = TaskText.actions(task(d, problem("o1 o2", "(s o1)", "(g)", "")));
    assertEquals(List.of("a o2: (p o2) -> +(g)", "b o1: -> +(p o1)", "b o2: -> +(p o2)"), actions);
  }

  @Test
  void groundingIsDeterministic() {
    String d = domain(":adl :typing", "box place", "(in ?b - box ?p - place) (at ?p - place)", "",
        "(:action go :parameters (?from ?to - place) :precondition (at ?from)"
            + " :effect (and (not (at ?from)) (at ?to) (forall (?b - box) (when (in ?b ?from) (in ?b ?to)))))");
    String p = problem("b1 b2 b3 - box x y z - place", "(at x) (in b1 x) (in b3 y)", "(in b3 z)", "");
    GroundTask first = task(d, p);
    GroundTask second = task(d, p);
    assertEquals(first.facts(), second.facts());
    assertEquals(TaskText.actions(first), TaskText.actions(second));
  }

  @Test
  void initialStateHoldsTheInitialFluentFacts() {
    GroundTask t = task(COSTS, problem("x y", COSTS_INIT, "(at y)", ""));
    assertEquals(List.of("(at x)"), TaskText.initialFacts(t));
    assertTrue(t.actions().get(0).cost() instanceof NumericExpr.Constant);
  }
}
