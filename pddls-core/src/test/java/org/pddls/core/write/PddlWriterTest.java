package org.pddls.core.write;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.pddls.core.model.Action;
import org.pddls.core.model.And;
import org.pddls.core.model.AndEffect;
import org.pddls.core.model.Arithmetic;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Comparison;
import org.pddls.core.model.Context;
import org.pddls.core.model.ContextReference;
import org.pddls.core.model.Delete;
import org.pddls.core.model.DerivedPredicate;
import org.pddls.core.model.Domain;
import org.pddls.core.model.DurativeAction;
import org.pddls.core.model.Effect;
import org.pddls.core.model.FluentAssignment;
import org.pddls.core.model.FluentUpdate;
import org.pddls.core.model.ForallEffect;
import org.pddls.core.model.Formula;
import org.pddls.core.model.FunctionDeclaration;
import org.pddls.core.model.FunctionTerm;
import org.pddls.core.model.Imply;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.IriRef;
import org.pddls.core.model.IsViolated;
import org.pddls.core.model.Length;
import org.pddls.core.model.Metric;
import org.pddls.core.model.Modal;
import org.pddls.core.model.Not;
import org.pddls.core.model.NumberLiteral;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.Optimization;
import org.pddls.core.model.Or;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.Preference;
import org.pddls.core.model.Problem;
import org.pddls.core.model.Quantified;
import org.pddls.core.model.Quantifier;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.SpecialValue;
import org.pddls.core.model.TermMapping;
import org.pddls.core.model.TimeSpecifier;
import org.pddls.core.model.Timed;
import org.pddls.core.model.TimedEffect;
import org.pddls.core.model.TimedLiteral;
import org.pddls.core.model.Type;
import org.pddls.core.model.TypedName;
import org.pddls.core.model.Variable;
import org.pddls.core.model.WhenEffect;

/** The writer on models built in code: layout, spelling, and the text of every construct. */
class PddlWriterTest {

  private static final SourceSpan N = SourceSpan.NONE;
  private static final PddlWriter PDDLS = PddlWriter.create(WriterSettings.PDDLS);
  private static final PddlWriter PLAIN = PddlWriter.create(WriterSettings.PLAIN_PDDL);

  static Domain sampleDomain() {
    return Domain.builder("Logistics")
        .requirement(":strips")
        .requirement(":Typing")
        .requirement(":SEMANTICS")
        .context(
            new Context(
                List.of(
                    new TermMapping("truck", IriRef.bare("uri:cril/truck"), N),
                    new ContextReference(new IriRef("contexts/k.jsonld", IriRef.Form.QUOTED, N), N),
                    new TermMapping("@vocab", new IriRef("http://example.org/", IriRef.Form.ANGLE, N), N)),
                N))
        .type(TypedName.of("Truck", "vehicle"))
        .type(TypedName.of("airplane", "vehicle"))
        .type(new TypedName("place", new Type.Either(List.of("location", "city")), N))
        .constant(TypedName.of("depot", "place"))
        .predicate(
            new PredicateDeclaration(
                "at", List.of(TypedName.of("?v", "vehicle"), TypedName.of("?p", "place")), N))
        .predicate(new PredicateDeclaration("ready", List.of(), N))
        .function(new FunctionDeclaration("total-cost", List.of(), Type.of("number"), N))
        .function(
            new FunctionDeclaration(
                "dist", List.of(TypedName.of("?a", "place"), TypedName.of("?b", "place")), null, N))
        .structure(
            new Action(
                "drive",
                List.of(TypedName.of("?t", "Truck"), TypedName.of("?from", "place"), TypedName.of("?to", "place")),
                new And(
                    List.of(
                        Atom.of("at", "?t", "?from"),
                        new Not(new Comparison("=", Variable.of("?from"), Variable.of("?to"), N), N)),
                    N),
                new AndEffect(
                    List.of(
                        Atom.of("at", "?t", "?to"),
                        new Delete(Atom.of("at", "?t", "?from"), N),
                        new FluentUpdate(
                            "increase",
                            fn("total-cost"),
                            new FunctionTerm("dist", List.of(Variable.of("?from"), Variable.of("?to")), N),
                            N)),
                    N),
                N))
        .structure(new Action("noop", List.of(), null, new AndEffect(List.of(), N), N))
        .build();
  }

  @Test
  void writesDomainCanonically() {
    assertEquals(
        """
        (define (domain Logistics)
          (:requirements :strips :Typing :SEMANTICS)
          (:context
            truck - uri:cril/truck
            "contexts/k.jsonld"
            @vocab - http://example.org/)
          (:types Truck airplane - vehicle place - (either location city))
          (:constants depot - place)
          (:predicates
            (at ?v - vehicle ?p - place)
            (ready))
          (:functions
            (total-cost) - number
            (dist ?a ?b - place))

          (:action drive
            :parameters (?t - Truck ?from ?to - place)
            :precondition (and (at ?t ?from) (not (= ?from ?to)))
            :effect (and
              (at ?t ?to)
              (not (at ?t ?from))
              (increase (total-cost) (dist ?from ?to))))

          (:action noop
            :parameters ()
            :effect (and))
        )
        """,
        PDDLS.write(sampleDomain()));
  }

  @Test
  void plainPddlHasNoContextNorSemantics() {
    String plain = PLAIN.write(sampleDomain());
    assertTrue(plain.contains("(:requirements :strips :Typing)\n  (:types"), plain);
    assertTrue(!plain.contains(":context") && !plain.contains("SEMANTICS"), plain);
  }

  @Test
  void plainPddlOmitsRequirementsLeftEmpty() {
    Domain d = Domain.builder("d").requirement(":semantics").build();
    assertEquals("(define (domain d)\n)\n", PLAIN.write(d));
    assertEquals("(define (domain d)\n  (:requirements :semantics)\n)\n", PDDLS.write(d));
  }

  @Test
  void writesProblemSectionsInOrder() {
    Problem p =
        Problem.builder("p1", "Logistics")
            .requirement(":semantics")
            .context(new Context(List.of(new TermMapping("t1", IriRef.bare("k:T1"), N)), N))
            .object(TypedName.of("t1", "truck"))
            .object(TypedName.of("t2", "truck"))
            .object(TypedName.of("a", "place"))
            .init(Atom.of("at", "t1", "a"))
            .init(new FluentAssignment(fn("total-cost"), NumberLiteral.of("0.50"), N))
            .init(new TimedLiteral(new BigDecimal("10"), new Not(Atom.of("ready"), N), N))
            .goal(new And(List.of(Atom.of("at", "t1", "a"), new Preference("p0", Atom.of("ready"), N)), N))
            .constraints(new Modal("always", List.of(), List.of(Atom.of("ready")), N))
            .metric(
                new Metric(
                    Optimization.MINIMIZE,
                    new Arithmetic("+", List.of(fn("total-cost"), new IsViolated("p0", N)), N),
                    N))
            .length(new Length(5, 2, N))
            .build();
    assertEquals(
        """
        (define (problem p1)
          (:domain Logistics)
          (:requirements :semantics)
          (:context
            t1 - k:T1)
          (:objects t1 t2 - truck a - place)
          (:init
            (at t1 a)
            (= (total-cost) 0.50)
            (at 10 (not (ready))))
          (:goal (and (at t1 a) (preference p0 (ready))))
          (:constraints (always (ready)))
          (:metric minimize (+ (total-cost) (is-violated p0)))
          (:length (:serial 5) (:parallel 2))
        )
        """,
        PDDLS.write(p));
  }

  @Test
  void emptyInitIsStillWritten() {
    assertEquals("(define (problem p)\n  (:domain d)\n  (:init)\n)\n", PDDLS.write(Problem.builder("p", "d").build()));
  }

  static Stream<Arguments> formulas() {
    Formula p = Atom.of("p", "?x", "c");
    Formula q = Atom.of("q");
    return Stream.of(
        Arguments.of(p, "(p ?x c)"),
        Arguments.of(new Not(p, N), "(not (p ?x c))"),
        Arguments.of(new And(List.of(), N), "(and)"),
        Arguments.of(new Or(List.of(p, q), N), "(or (p ?x c) (q))"),
        Arguments.of(new Imply(p, q, N), "(imply (p ?x c) (q))"),
        Arguments.of(
            new Quantified(Quantifier.EXISTS, List.of(TypedName.of("?x", "t"), TypedName.of("?y", null)), p, N),
            "(exists (?x - t ?y) (p ?x c))"),
        Arguments.of(
            new Quantified(
                Quantifier.FORALL,
                List.of(new TypedName("?x", new Type.Either(List.of("a", "B")), N)),
                p,
                N),
            "(forall (?x - (either a B)) (p ?x c))"),
        Arguments.of(new Comparison("<=", fn("fuel", "?x"), NumberLiteral.of("1.5"), N), "(<= (fuel ?x) 1.5)"),
        Arguments.of(new Comparison("=", Variable.of("?x"), ObjectName.of("c"), N), "(= ?x c)"),
        Arguments.of(new Preference(null, q, N), "(preference (q))"),
        Arguments.of(new Preference("P1", q, N), "(preference P1 (q))"),
        Arguments.of(new Timed(TimeSpecifier.AT_START, q, N), "(at start (q))"),
        Arguments.of(new Timed(TimeSpecifier.OVER_ALL, q, N), "(over all (q))"),
        Arguments.of(new Timed(TimeSpecifier.AT_END, q, N), "(at end (q))"),
        Arguments.of(new Modal("sometime-after", List.of(), List.of(p, q), N), "(sometime-after (p ?x c) (q))"),
        Arguments.of(new Modal("within", List.of(new BigDecimal("10")), List.of(q), N), "(within 10 (q))"),
        Arguments.of(
            new Modal("hold-during", List.of(new BigDecimal("2"), new BigDecimal("7.25")), List.of(q), N),
            "(hold-during 2 7.25 (q))"),
        Arguments.of(
            new Comparison(
                "=",
                new SpecialValue(SpecialValue.Kind.DURATION, N),
                new Arithmetic("/", List.of(fn("d", "?a", "?b"), fn("speed")), N),
                N),
            "(= ?duration (/ (d ?a ?b) (speed)))"),
        Arguments.of(
            new Comparison(">", new Arithmetic("-", List.of(fn("f")), N), NumberLiteral.of("0"), N),
            "(> (- (f)) 0)"),
        Arguments.of(new Atom("at", List.of(fn("loc", "?t")), N), "(at (loc ?t))"));
  }

  @ParameterizedTest
  @MethodSource("formulas")
  void writesFormula(Formula formula, String expected) {
    String text = PDDLS.write(Problem.builder("p", "d").goal(formula).build());
    assertTrue(text.contains("\n  (:goal " + expected + ")\n"), text);
  }

  static Stream<Arguments> effects() {
    Atom p = Atom.of("p", "?x");
    return Stream.of(
        Arguments.of(p, "(p ?x)"),
        Arguments.of(new Delete(p, N), "(not (p ?x))"),
        Arguments.of(new AndEffect(List.of(p), N), "(and (p ?x))"),
        Arguments.of(new ForallEffect(List.of(TypedName.of("?y", "t")), p, N), "(forall (?y - t) (p ?x))"),
        Arguments.of(new WhenEffect(Atom.of("q"), new Delete(p, N), N), "(when (q) (not (p ?x)))"),
        Arguments.of(new FluentUpdate("scale-up", fn("f", "?x"), NumberLiteral.of("2"), N), "(scale-up (f ?x) 2)"),
        Arguments.of(
            new FluentUpdate(
                "decrease",
                fn("fuel"),
                new Arithmetic("*", List.of(new SpecialValue(SpecialValue.Kind.CONTINUOUS_TIME, N), fn("rate")), N),
                N),
            "(decrease (fuel) (* #t (rate)))"),
        Arguments.of(
            new FluentUpdate("assign", fn("loc", "?x"), new SpecialValue(SpecialValue.Kind.UNDEFINED, N), N),
            "(assign (loc ?x) undefined)"),
        Arguments.of(new TimedEffect(TimeSpecifier.AT_END, p, N), "(at end (p ?x))"));
  }

  @ParameterizedTest
  @MethodSource("effects")
  void writesEffect(Effect effect, String expected) {
    Domain d = Domain.builder("d").structure(new Action("a", List.of(), null, effect, N)).build();
    String text = PDDLS.write(d);
    assertTrue(text.contains("\n    :effect " + expected + ")\n"), text);
  }

  static Stream<Arguments> initElements() {
    return Stream.of(
        Arguments.of(Atom.of("p", "a", "B"), "(p a B)"),
        Arguments.of(new Not(Atom.of("p"), N), "(not (p))"),
        Arguments.of(new FluentAssignment(fn("f", "a"), NumberLiteral.of("-3.0"), N), "(= (f a) -3.0)"),
        Arguments.of(new FluentAssignment(fn("loc", "a"), ObjectName.of("b"), N), "(= (loc a) b)"),
        Arguments.of(new TimedLiteral(new BigDecimal("2.5"), Atom.of("p"), N), "(at 2.5 (p))"));
  }

  @ParameterizedTest
  @MethodSource("initElements")
  void writesInitElement(InitElement element, String expected) {
    String text = PDDLS.write(Problem.builder("p", "d").init(element).build());
    assertTrue(text.contains("\n  (:init\n    " + expected + ")\n"), text);
  }

  @Test
  void writesStructuresOfEveryKind() {
    Domain d =
        Domain.builder("d")
            .structure(
                new DurativeAction(
                    "fly",
                    List.of(TypedName.of("?a", "plane")),
                    new Comparison("=", new SpecialValue(SpecialValue.Kind.DURATION, N), NumberLiteral.of("5"), N),
                    new Timed(TimeSpecifier.AT_START, Atom.of("ready", "?a"), N),
                    new TimedEffect(TimeSpecifier.AT_END, new Delete(Atom.of("ready", "?a"), N), N),
                    N))
            .structure(
                new DerivedPredicate(
                    "above", List.of(TypedName.of("?x", null), TypedName.of("?y", null)), Atom.of("on", "?x", "?y"), N))
            .constraints(new Modal("at-most-once", List.of(), List.of(Atom.of("ready", "c")), N))
            .build();
    assertEquals(
        """
        (define (domain d)
          (:constraints (at-most-once (ready c)))

          (:durative-action fly
            :parameters (?a - plane)
            :duration (= ?duration 5)
            :condition (at start (ready ?a))
            :effect (at end (not (ready ?a))))

          (:derived (above ?x ?y) (on ?x ?y))
        )
        """,
        PDDLS.write(d));
  }

  @Test
  void breaksLongFormulasOverIndentedLines() {
    List<Formula> atoms = new ArrayList<>();
    for (int i = 0; i < 6; i++) {
      atoms.add(Atom.of("connected-location", "?from" + i, "?to" + i));
    }
    Formula goal = new Quantified(Quantifier.FORALL, List.of(TypedName.of("?x", "t")), new And(atoms, N), N);
    String text = PDDLS.write(Problem.builder("p", "d").goal(new Not(goal, N)).build());
    assertTrue(
        text.contains(
            """
              (:goal (not (forall (?x - t)
                (and
                  (connected-location ?from0 ?to0)
            """),
        text);
    text.lines().forEach(line -> assertTrue(line.length() <= 80, line));
  }

  @Test
  void untypedNamesBeforeTypedOnesKeepTheirMeaning() {
    Domain d =
        Domain.builder("d")
            .constant(TypedName.of("a", null))
            .constant(TypedName.of("b", "t"))
            .function(new FunctionDeclaration("f", List.of(), null, N))
            .function(new FunctionDeclaration("g", List.of(), Type.of("loc"), N))
            .build();
    String text = PDDLS.write(d);
    assertTrue(text.contains("(:constants a - object b - t)"), text);
    assertTrue(text.contains("(f) - number\n    (g) - loc)"), text);
  }

  @Test
  void theAppendableIsThePrimitive() {
    StringBuilder sb = new StringBuilder("> ");
    PDDLS.write(sampleDomain(), sb);
    assertEquals("> " + PDDLS.write(sampleDomain()), sb.toString());
  }

  @Test
  void ioFailureIsUnchecked() {
    Appendable broken =
        new Appendable() {
          @Override
          public Appendable append(CharSequence csq) throws IOException {
            throw new IOException("disk full");
          }

          @Override
          public Appendable append(CharSequence csq, int start, int end) throws IOException {
            throw new IOException("disk full");
          }

          @Override
          public Appendable append(char c) throws IOException {
            throw new IOException("disk full");
          }
        };
    assertThrows(UncheckedIOException.class, () -> PDDLS.write(sampleDomain(), broken));
  }

  private static FunctionTerm fn(String name, String... args) {
    return new FunctionTerm(
        name,
        Stream.of(args).map(a -> a.startsWith("?") ? (org.pddls.core.model.Term) Variable.of(a) : ObjectName.of(a)).toList(),
        N);
  }
}
