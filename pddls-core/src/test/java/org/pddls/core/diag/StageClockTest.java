package org.pddls.core.diag;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import org.junit.jupiter.api.Test;
import org.pddls.core.check.CheckSettings;
import org.pddls.core.check.ModelChecker;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.parser.PddlParser;

/**
 * Stages that do not bound their own work end at the call's deadline: a deadline that has passed before they
 * start stops them within {@value StageClock#INTERVAL} steps, whatever the size of their input.
 */
class StageClockTest {

  private static final String DOMAIN = "(define (domain d) (:requirements :typing) (:types thing)"
      + " (:predicates (on-table ?x - thing)))";

  private static String problem(int objects) {
    StringBuilder sb = new StringBuilder("(define (problem p) (:domain d) (:objects");
    for (int i = 0; i < objects; i++) {
      sb.append(" o").append(i).append(" - thing");
    }
    sb.append(") (:init");
    for (int i = 0; i < objects; i++) {
      sb.append(" (on-table o").append(i).append(')');
    }
    return sb.append(") (:goal (on-table o0)))").toString();
  }

  private static Deadline passed() {
    return Deadline.after(Duration.ofNanos(1));
  }

  @Test
  void aClockWithoutADeadlineNeverStops() {
    StageClock clock = StageClock.of("counting", SourceSpan.NONE, Deadline.NONE);
    for (int i = 0; i < 10 * StageClock.INTERVAL; i++) {
      clock.tick();
    }
    clock.check();
  }

  @Test
  void aPassedDeadlineStopsTheLoopWithinOneInterval() {
    StageClock clock = StageClock.of("counting", SourceSpan.at("f.pddl", 0, 0), passed());
    StageClock.DeadlinePassedException e = assertThrows(StageClock.DeadlinePassedException.class, () -> {
      for (int i = 0; i < StageClock.INTERVAL; i++) {
        clock.tick();
      }
    });
    Diagnostic d = e.diagnostics().get(0);
    assertEquals("timeout", d.code());
    assertEquals("f.pddl", d.span().file());
    assertTrue(d.message().startsWith("counting did not finish by the deadline of "), d::format);
  }

  @Test
  void parsingEndsAtTheCallsDeadline() {
    String text = problem(5_000);
    StageClock.DeadlinePassedException e = assertThrows(StageClock.DeadlinePassedException.class,
        () -> CallDeadline.within(passed(), () -> PddlParser.create().parse(text, "big.pddl", x -> {})));
    Diagnostic d = e.diagnostics().get(0);
    assertEquals("parsing big.pddl did not finish by the deadline of 0.000000001 s", d.message());
    // Where the parse had got to: past the first 4,096 tokens, on the one line of the text.
    assertEquals("big.pddl", d.span().file());
    assertEquals(1, d.span().line());
    assertTrue(d.span().column() > StageClock.INTERVAL, d::format);
    // Without a deadline the same text parses.
    assertEquals(5_000, ((Problem) PddlParser.create().parse(text, "big.pddl", x -> {})).objects().size());
  }

  @Test
  void checkingEndsAtTheCallsDeadline() {
    Domain domain = (Domain) PddlParser.create().parse(DOMAIN, "d.pddl", d -> {});
    Problem problem = (Problem) PddlParser.create().parse(problem(5_000), "big.pddl", d -> {});
    ModelChecker checker = ModelChecker.create(CheckSettings.LENIENT);
    StageClock.DeadlinePassedException e = assertThrows(StageClock.DeadlinePassedException.class,
        () -> CallDeadline.within(passed(), () -> {
          checker.check(problem, domain, ErrorHandler.silent());
          return null;
        }));
    assertEquals("checking problem p did not finish by the deadline of 0.000000001 s", e.diagnostics().get(0).message());
    checker.check(problem, domain, ErrorHandler.silent());
  }
}
