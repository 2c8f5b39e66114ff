package org.pddls.core.parser;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.Severity;
import org.pddls.core.diag.SyntaxException;
import org.pddls.core.model.*;

/** What the parser makes of representative snippets: the model, compared without positions. */
class PositiveParseTest {

  private final PddlParser parser = PddlParser.create();

  private Domain domain(String body) {
    return parser.parseDomain("(define (domain d) " + body + ")", "test.pddl", d -> {});
  }

  private Problem problem(String body) {
    return parser.parseProblem("(define (problem p) (:domain d) " + body + ")", "test.pddl", d -> {});
  }

  private static SourceSpan none() {
    return SourceSpan.NONE;
  }

  private static Atom atom(String p, String... args) {
    return Atom.of(p, args);
  }

  @Test
  void domainSectionsAndTypedLists() {
    Domain d =
        domain(
            "(:requirements :STRIPS :typing :semantics) (:types truck plane - vehicle place - (either a b) c)"
                + " (:constants Depot1 - place) (:predicates (at ?v - vehicle ?p - (either place loc)) (empty))"
                + " (:functions (fuel ?v - vehicle) (total-cost) - number (loc ?v) - place (old))");
    assertEquals(List.of(":STRIPS", ":typing", ":semantics"), d.requirements());
    assertEquals(
        List.of(
            TypedName.of("truck", "vehicle"),
            TypedName.of("plane", "vehicle"),
            new TypedName("place", new Type.Either(List.of("a", "b")), none()),
            TypedName.of("c", null)),
        d.types());
    assertEquals(List.of(TypedName.of("Depot1", "place")), d.constants());
    PredicateDeclaration at = d.predicates().get(0);
    assertEquals("at", at.name());
    assertEquals(new Type.Either(List.of("place", "loc")), at.parameters().get(1).type());
    assertEquals(0, d.predicates().get(1).arity());
    List<FunctionDeclaration> f = d.functions();
    assertEquals(Type.of("number"), f.get(0).type());
    assertEquals(Type.of("number"), f.get(1).type());
    assertEquals(Type.of("place"), f.get(2).type());
    assertNull(f.get(3).type());
  }

  @Test
  void originalSpellingIsKeptAndKeywordsAreCaseInsensitive() {
    Domain d =
        domain(
            "(:PREDICATES (On ?X ?Y)) (:Action Move-It :Parameters (?X ?Y) :Precondition (AND (On ?X ?Y))"
                + " :Effect (AND (NOT (On ?X ?Y))))");
    Action a = d.actions().get(0);
    assertEquals("Move-It", a.name());
    assertEquals(new And(List.of(atom("On", "?X", "?Y")), none()), a.precondition());
    assertEquals(
        new AndEffect(List.of(new Delete(atom("On", "?X", "?Y"), none())), none()), a.effect());
  }

  @Test
  void keywordsAreNamesWherePddlAllowsNames() {
    Problem p =
        problem(
            "(:objects start end at over all - place either number) (:init (at start end) (over all at))"
                + " (:goal (and (at end start) (within at)))");
    assertEquals("start", p.objects().get(0).name());
    assertEquals(List.of(atom("at", "start", "end"), atom("over", "all", "at")), p.init());
    assertEquals(new And(List.of(atom("at", "end", "start"), atom("within", "at")), none()), p.goal());
  }

  @Test
  void emptyPreconditionAndEffect() {
    Domain d = domain("(:action a :parameters () :precondition () :effect ()) (:action b :precondition (and))");
    assertEquals(new And(List.of(), none()), d.actions().get(0).precondition());
    assertEquals(new AndEffect(List.of(), none()), d.actions().get(0).effect());
    assertEquals(new And(List.of(), none()), d.actions().get(1).precondition());
    assertNull(d.actions().get(1).effect());
  }

  @Test
  void goalDescriptions() {
    Domain d =
        domain(
            "(:action a :parameters (?x - t) :precondition (and (or (p ?x) (not (q))) (imply (p ?x) (q))"
                + " (exists (?y) (r ?x ?y)) (forall (?z - t) (= ?z ?x)) (< (f ?x) 3.50) (>= total (- (g) 1))))");
    And pre = (And) d.actions().get(0).precondition();
    assertEquals(new Or(List.of(atom("p", "?x"), new Not(atom("q"), none())), none()), pre.operands().get(0));
    assertInstanceOf(Imply.class, pre.operands().get(1));
    assertEquals(
        new Quantified(Quantifier.EXISTS, List.of(TypedName.of("?y", null)), atom("r", "?x", "?y"), none()),
        pre.operands().get(2));
    Quantified forall = (Quantified) pre.operands().get(3);
    assertEquals(new Comparison("=", Variable.of("?z"), Variable.of("?x"), none()), forall.body());
    Comparison less = (Comparison) pre.operands().get(4);
    assertEquals(new FunctionTerm("f", List.of(Variable.of("?x")), none()), less.left());
    assertEquals(2, ((NumberLiteral) less.right()).value().scale(), "scale kept as written");
    Comparison ge = (Comparison) pre.operands().get(5);
    assertEquals(new FunctionTerm("total", List.of(), none()), ge.left(), "bare 0-ary function");
    assertEquals(
        new Arithmetic(
            "-", List.of(new FunctionTerm("g", List.of(), none()), NumberLiteral.of("1")), none()),
        ge.right());
  }

  @Test
  void effects() {
    Domain d =
        domain(
            "(:action a :parameters (?x) :effect (and (p ?x) (forall (?y) (when (q ?y) (not (p ?y))))"
                + " (increase (total-cost) 2) (decrease fuel (* 2 (f ?x))) (scale-up (g) 1.5) (scale-down (g) 2)"
                + " (assign (loc ?x) home) (assign (loc ?x) undefined) (assign (h) (- 1))))");
    List<Effect> e = ((AndEffect) d.actions().get(0).effect()).effects();
    assertEquals(atom("p", "?x"), e.get(0));
    assertEquals(
        new ForallEffect(
            List.of(TypedName.of("?y", null)),
            new WhenEffect(atom("q", "?y"), new Delete(atom("p", "?y"), none()), none()),
            none()),
        e.get(1));
    assertEquals(
        new FluentUpdate("increase", new FunctionTerm("total-cost", List.of(), none()), NumberLiteral.of("2"), none()),
        e.get(2));
    FluentUpdate decrease = (FluentUpdate) e.get(3);
    assertEquals(new FunctionTerm("fuel", List.of(), none()), decrease.target(), "bare 0-ary target");
    assertEquals("scale-up", ((FluentUpdate) e.get(4)).operator());
    assertEquals(ObjectName.of("home"), ((FluentUpdate) e.get(6)).value());
    assertEquals(new SpecialValue(SpecialValue.Kind.UNDEFINED, none()), ((FluentUpdate) e.get(7)).value());
    assertEquals(new Arithmetic("-", List.of(NumberLiteral.of("1")), none()), ((FluentUpdate) e.get(8)).value());
  }

  @Test
  void durativeAction() {
    Domain d =
        domain(
            "(:durative-action fly :parameters (?p - plane) :duration (and (<= ?duration 10) (>= ?duration (f ?p)))"
                + " :condition (and (at start (ready ?p)) (over all (flying ?p)) (at end (ok)))"
                + " :effect (and (at start (not (ready ?p))) (at end (landed ?p)) (increase (fuel ?p) (* #t 2))))");
    DurativeAction a = (DurativeAction) d.structures().get(0);
    SpecialValue duration = new SpecialValue(SpecialValue.Kind.DURATION, none());
    assertEquals(
        new And(
            List.of(
                new Comparison("<=", duration, NumberLiteral.of("10"), none()),
                new Comparison(">=", duration, new FunctionTerm("f", List.of(Variable.of("?p")), none()), none())),
            none()),
        a.duration());
    assertEquals(
        new And(
            List.of(
                new Timed(TimeSpecifier.AT_START, atom("ready", "?p"), none()),
                new Timed(TimeSpecifier.OVER_ALL, atom("flying", "?p"), none()),
                new Timed(TimeSpecifier.AT_END, atom("ok"), none())),
            none()),
        a.condition());
    List<Effect> e = ((AndEffect) a.effect()).effects();
    assertEquals(new TimedEffect(TimeSpecifier.AT_START, new Delete(atom("ready", "?p"), none()), none()), e.get(0));
    FluentUpdate continuous = (FluentUpdate) e.get(2);
    assertEquals(
        new Arithmetic(
            "*", List.of(new SpecialValue(SpecialValue.Kind.CONTINUOUS_TIME, none()), NumberLiteral.of("2")), none()),
        continuous.value());
    Domain d2 = domain("(:durative-action g :parameters () :duration (at start (<= ?duration 3)) :condition () :effect ())");
    assertInstanceOf(Timed.class, ((DurativeAction) d2.structures().get(0)).duration());
  }

  @Test
  void derivedPredicatesAndConstraints() {
    Domain d =
        domain(
            "(:derived (above ?x - block ?y) (or (on ?x ?y) (exists (?z) (and (on ?x ?z) (above ?z ?y)))))"
                + " (:constraints (and (always (p)) (sometime (q)) (within 10 (q)) (at-most-once (p))"
                + " (sometime-after (p) (q)) (sometime-before (p) (q)) (always-within 5 (p) (q))"
                + " (hold-during 2 4 (p)) (hold-after 3 (q)) (at end (p)) (preference pref1 (always (q))) (preference (p))))");
    DerivedPredicate derived = (DerivedPredicate) d.structures().get(0);
    assertEquals("above", derived.name());
    assertEquals(TypedName.of("?x", "block"), derived.parameters().get(0));
    List<Formula> c = ((And) d.constraints()).operands();
    assertEquals(new Modal("always", List.of(), List.of(atom("p")), none()), c.get(0));
    assertEquals(new Modal("within", List.of(new BigDecimal("10")), List.of(atom("q")), none()), c.get(2));
    assertEquals(new Modal("always-within", List.of(new BigDecimal("5")), List.of(atom("p"), atom("q")), none()), c.get(6));
    assertEquals(
        new Modal("hold-during", List.of(new BigDecimal("2"), new BigDecimal("4")), List.of(atom("p")), none()), c.get(7));
    assertEquals(new Timed(TimeSpecifier.AT_END, atom("p"), none()), c.get(9));
    assertEquals(new Preference("pref1", new Modal("always", List.of(), List.of(atom("q")), none()), none()), c.get(10));
    assertEquals(new Preference(null, atom("p"), none()), c.get(11));
  }

  @Test
  void problemSections() {
    Problem p =
        problem(
            "(:requirements :fluents) (:objects a b - obj c) (:init (p a) (not (p b)) (= (f a) 3) (= (g) -1.50)"
                + " (= (loc a) b) (at 10 (p c)) (at 2.5 (not (p a)))) (:goal (and (p a)))"
                + " (:constraints (preference g1 (sometime (p b))))"
                + " (:metric maximize (- (+ (f a) (* 2 (is-violated g1))) (total-time))) (:length (:serial 5) (:parallel 3))");
    assertEquals("d", p.domain());
    assertEquals(List.of(TypedName.of("a", "obj"), TypedName.of("b", "obj"), TypedName.of("c", null)), p.objects());
    List<InitElement> init = p.init();
    assertEquals(new Not(atom("p", "b"), none()), init.get(1));
    assertEquals(
        new FluentAssignment(new FunctionTerm("f", List.of(ObjectName.of("a")), none()), NumberLiteral.of("3"), none()),
        init.get(2));
    assertEquals(new BigDecimal("-1.50"), ((NumberLiteral) ((FluentAssignment) init.get(3)).value()).value());
    assertEquals(ObjectName.of("b"), ((FluentAssignment) init.get(4)).value());
    assertEquals(new TimedLiteral(new BigDecimal("10"), atom("p", "c"), none()), init.get(5));
    assertEquals(new TimedLiteral(new BigDecimal("2.5"), new Not(atom("p", "a"), none()), none()), init.get(6));
    Metric m = p.metric();
    assertEquals(Optimization.MAXIMIZE, m.optimization());
    Arithmetic minus = (Arithmetic) m.expression();
    assertEquals(new SpecialValue(SpecialValue.Kind.TOTAL_TIME, none()), minus.operands().get(1));
    Arithmetic plus = (Arithmetic) minus.operands().get(0);
    Arithmetic times = (Arithmetic) plus.operands().get(1);
    assertEquals(new IsViolated("g1", none()), times.operands().get(1));
    assertEquals(new Length(5, 3, none()), p.length());
    assertInstanceOf(Preference.class, p.constraints());
  }

  @Test
  void metricWithBareFunctionsAndTotalTime() {
    assertEquals(
        new FunctionTerm("total-cost", List.of(), none()), problem("(:init) (:goal ()) (:metric minimize total-cost)").metric().expression());
    assertEquals(
        new SpecialValue(SpecialValue.Kind.TOTAL_TIME, none()),
        problem("(:init) (:goal ()) (:metric minimize total-time)").metric().expression());
  }

  @Test
  void contextEntriesInAnyOrderAndIriForms() {
    Problem p =
        parser.parseProblem(
            "(define (problem p) (:context \"contexts/kitchen.jsonld\" @vocab - http://example.org/vocab#"
                + " clear - uri:cril/action/clear <http://example.org/ctx> k:Item - <http://ex.org/Item>"
                + " Start - urn:x:y n - \"relative/iri\" http://api.conceptnet.io/c/en/north)"
                + " (:domain d) (:init) (:goal (and)))",
            "ctx.pddls",
            d -> {});
    List<ContextEntry> e = p.context().entries();
    assertEquals(new ContextReference(new IriRef("contexts/kitchen.jsonld", IriRef.Form.QUOTED, none()), none()), e.get(0));
    assertEquals(new TermMapping("@vocab", IriRef.bare("http://example.org/vocab#"), none()), e.get(1));
    assertEquals(new TermMapping("clear", IriRef.bare("uri:cril/action/clear"), none()), e.get(2));
    assertEquals(new ContextReference(new IriRef("http://example.org/ctx", IriRef.Form.ANGLE, none()), none()), e.get(3));
    assertEquals(new TermMapping("k:Item", new IriRef("http://ex.org/Item", IriRef.Form.ANGLE, none()), none()), e.get(4));
    assertEquals(new TermMapping("Start", IriRef.bare("urn:x:y"), none()), e.get(5));
    assertEquals(new TermMapping("n", new IriRef("relative/iri", IriRef.Form.QUOTED, none()), none()), e.get(6));
    assertEquals(new ContextReference(IriRef.bare("http://api.conceptnet.io/c/en/north"), none()), e.get(7));
    assertEquals(8, e.size());
  }

  @Test
  void contextInADomainAmongOtherSections() {
    Domain d = domain("(:requirements :strips :semantics) (:context k - uri:a/b) (:predicates (k))");
    assertEquals(List.of(new TermMapping("k", IriRef.bare("uri:a/b"), none())), d.context().entries());
  }

  @Test
  void quirksWarnByDefaultAndFailWhenStrict() {
    String text = "(define (domain d) (:predicates (p)) (:constants c) (:types t))";
    List<Diagnostic> seen = new ArrayList<>();
    Domain d = parser.parseDomain(text, "q.pddl", seen::add);
    assertEquals(List.of(TypedName.of("c", null)), d.constants());
    assertEquals(2, seen.size());
    assertTrue(seen.stream().allMatch(x -> x.severity() == Severity.WARNING && x.code().equals("section-order")));
    PddlParser strict = PddlParser.create(ParserSettings.builder().strict(true).build());
    SyntaxException e = assertThrows(SyntaxException.class, () -> strict.parse(text, "q.pddl", x -> {}));
    assertEquals("section-order", e.errors().get(0).code());
    assertEquals(1, e.line());
    assertEquals(38, e.column());
  }

  @Test
  void wrongDocumentKind() {
    SyntaxException e =
        assertThrows(
            SyntaxException.class,
            () -> parser.parseDomain("(define (problem p) (:domain d))", "p.pddl", x -> {}));
    assertEquals("wrong-kind", e.errors().get(0).code());
    assertTrue(e.getMessage().contains("expected a domain, found problem 'p'"), e.getMessage());
  }

  @Test
  void peerExamplesParse() throws Exception {
    java.nio.file.Path peer = java.nio.file.Path.of(System.getProperty("pddls.corpus", "/nonexistent"), "..", "peer", "ibm-pddls-demo2");
    org.junit.jupiter.api.Assumptions.assumeTrue(java.nio.file.Files.isDirectory(peer), "IBM's demo2 inputs absent: " + peer);
    Domain d = parser.parseDomain(peer.resolve("demo2_domain.pddls"), x -> {});
    Problem p = parser.parseProblem(peer.resolve("demo2_problem.pddls"), x -> {});
    assertEquals("pick-n-insert", d.actions().get(0).name());
    assertEquals(IriRef.bare("uri:cril/action/clear"), d.context().termMappings().get(0).iri());
    assertEquals("planners-demo2", p.domain());
    assertEquals(8, p.context().entries().size());
  }
}
