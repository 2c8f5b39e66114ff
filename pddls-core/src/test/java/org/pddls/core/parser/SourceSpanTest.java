package org.pddls.core.parser;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.pddls.core.model.Action;
import org.pddls.core.model.And;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Domain;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.Term;
import org.pddls.core.model.Variable;

/** Positions are 1-based, end at the last character, and count tabs and non-ASCII letters as one column. */
class SourceSpanTest {

  private static void assertSpan(SourceSpan s, int line, int column, int endLine, int endColumn) {
    assertEquals(
        List.of(line, column, endLine, endColumn),
        List.of(s.line(), s.column(), s.endLine(), s.endColumn()),
        s::toString);
  }

  @Test
  void spansOfNestedConstructs() {
    String text =
        "(define (domain d)\n"
            + "  (:predicates (p ?x))\n"
            + "  (:action a\n"
            + "\t:parameters (?x)\n"
            + "    :precondition (and (p ?x)\n"
            + "                       (p ?x))))\n";
    Domain d = PddlParser.create().parseDomain(text, "spans.pddl", x -> {});
    assertSpan(d.span(), 1, 1, 6, 32);
    assertEquals("spans.pddl", d.span().file());
    Action a = d.actions().get(0);
    assertSpan(a.span(), 3, 3, 6, 31);
    assertSpan(a.parameters().get(0).span(), 4, 15, 4, 16);
    And pre = (And) a.precondition();
    assertSpan(pre.span(), 5, 19, 6, 30);
    Atom second = (Atom) pre.operands().get(1);
    assertSpan(second.span(), 6, 24, 6, 29);
    Term x = second.arguments().get(0);
    assertSpan(x.span(), 6, 27, 6, 28);
    assertSpan(d.predicates().get(0).span(), 2, 16, 2, 21);
  }

  @Test
  void columnsCountCharactersNotBytes() {
    String text = "(define (problem p) (:domain d) (:init (été à) (q)))";
    var p = PddlParser.create().parseProblem(text, "u.pddl", x -> {});
    assertSpan(p.init().get(1).span(), 1, 48, 1, 50);
  }

  @Test
  void spansAtDifferentPlacesAreDifferent() {
    SourceSpan a = SourceSpan.at("d.pddl", 1, 2);
    SourceSpan b = SourceSpan.at("d.pddl", 3, 4);
    assertEquals(2, java.util.Set.of(a, b).size());
    assertNotEquals(a, b);
    assertEquals(a, SourceSpan.at("d.pddl", 1, 2));
    assertNotEquals(a, SourceSpan.at("e.pddl", 1, 2));
  }

  @Test
  void constructsWrittenInDifferentPlacesAreStillEqual() {
    Atom here = new Atom("on", List.of(new ObjectName("a", SourceSpan.at("p.pddl", 1, 5))), SourceSpan.at("p.pddl", 1, 1));
    Atom there = new Atom("on", List.of(new ObjectName("a", SourceSpan.at("q.pddl", 7, 9))), SourceSpan.at("q.pddl", 7, 5));
    assertEquals(here, there);
    assertEquals(here.hashCode(), there.hashCode());
    assertNotEquals(here, new Atom("on", List.of(new ObjectName("b", SourceSpan.NONE)), SourceSpan.NONE));
    assertNotEquals(here, new Atom("on", List.of(new Variable("?a", SourceSpan.NONE)), SourceSpan.NONE));
  }
}
