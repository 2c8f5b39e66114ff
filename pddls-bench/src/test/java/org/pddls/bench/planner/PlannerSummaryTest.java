package org.pddls.bench.planner;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

/** The summary arithmetic on made-up rows (times in seconds). */
class PlannerSummaryTest {

  private static Attempt solved(double seconds, int length) {
    return new Attempt(Attempt.Status.SOLVED, seconds * 1e9, length, length, Attempt.Verdict.VALID,
        Attempt.Verdict.VALID, "");
  }

  private static Attempt status(Attempt.Status status) {
    return Attempt.failed(status, 30e9, "");
  }

  private static final List<PlannerRow> ROWS = List.of(
      new PlannerRow("a", solved(1, 10), solved(1, 10)),   // time 1, length 1
      new PlannerRow("b", solved(8, 30), solved(2, 20)),   // time 4, length 1.5
      new PlannerRow("c", solved(1, 5), solved(4, 10)),    // time 0.25, length 0.5
      new PlannerRow("d", status(Attempt.Status.TIMEOUT), solved(3, 7)),
      new PlannerRow("e", solved(2, 4), status(Attempt.Status.TIMEOUT)),
      new PlannerRow("f", status(Attempt.Status.UNSOLVABLE), status(Attempt.Status.UNSOLVABLE)));

  @Test
  void ratiosAreOverTheProblemsBothSolved() {
    PlannerSummary s = PlannerSummary.of(ROWS);
    assertEquals(6, s.problems());
    assertEquals(3, s.bothSolved());
    assertEquals(4, s.oursSolved());
    assertEquals(4, s.fdSolved());
    assertEquals(1.0, s.coverageRatio().getAsDouble(), 1e-12);
    assertEquals(1.0, s.medianTimeRatio().getAsDouble(), 1e-12);
    assertEquals(1.0, s.geomeanTimeRatio().getAsDouble(), 1e-12); // (1 * 4 * 0.25)^(1/3)
    assertEquals(1.0, s.medianLengthRatio().getAsDouble(), 1e-12);
    assertEquals(1.0, s.meanLengthRatio().getAsDouble(), 1e-12); // (1 + 1.5 + 0.5) / 3
    assertEquals(List.of("e"), s.onlyOurs());
    assertEquals(List.of("d"), s.onlyFd());
    assertTrue(s.coverageMet());
    assertTrue(s.timeMet());
    assertEquals(0, s.exitCode());
  }

  @Test
  void theSlowSubsetKeepsTheProblemsWhereFastDownwardNeededASecondOrMore() {
    PlannerSummary s = PlannerSummary.of(ROWS);
    // a (FD 1 s, ratio 1), b (2 s, 4), c (4 s, 0.25) qualify; a row where FD needed 0.5 s does not.
    assertEquals(3, s.slowFdSolved());
    assertEquals(1.0, s.medianTimeRatioSlowFd().getAsDouble(), 1e-12);
    List<PlannerRow> withFast = new java.util.ArrayList<>(ROWS);
    withFast.add(new PlannerRow("g", solved(5, 5), solved(0.5, 5))); // ratio 10, FD under 1 s
    PlannerSummary t = PlannerSummary.of(withFast);
    assertEquals(3, t.slowFdSolved());
    assertEquals(1.0, t.medianTimeRatioSlowFd().getAsDouble(), 1e-12);
    assertEquals(2.5, t.medianTimeRatio().getAsDouble(), 1e-12); // 0.25, 1, 4, 10
  }

  @Test
  void evenCountMedianAndGeomean() {
    assertEquals(2.5, PlannerSummary.median(new double[] {4, 1, 2, 3}).getAsDouble(), 1e-12);
    assertEquals(4.0, PlannerSummary.geomean(new double[] {2, 8}).getAsDouble(), 1e-12);
    assertTrue(PlannerSummary.median(new double[0]).isEmpty());
  }

  @Test
  void anInvalidPlanIsNotCoverageAndFailsTheRun() {
    Attempt invalid = new Attempt(Attempt.Status.INVALID, 1e9, 3, 3, Attempt.Verdict.REJECTED,
        Attempt.Verdict.VALID, "VAL (exit 0): Goal not satisfied");
    PlannerSummary s = PlannerSummary.of(List.of(
        new PlannerRow("x", invalid, solved(1, 3)),
        new PlannerRow("y", solved(10, 3), solved(1, 3))));
    assertEquals(1, s.oursSolved());
    assertEquals(0.5, s.coverageRatio().getAsDouble(), 1e-12);
    assertEquals(10.0, s.medianTimeRatio().getAsDouble(), 1e-12);
    assertEquals(1, s.oursInvalid());
    assertFalse(s.coverageMet());
    assertFalse(s.timeMet());
    assertEquals(List.of("x"), s.onlyFd());
    assertEquals(1, s.exitCode());
  }

  @Test
  void aPlanVALCannotJudgeIsNeitherSolvedNorInvalid() {
    Attempt unchecked = new Attempt(Attempt.Status.UNCHECKED, 1e9, 3, 3, Attempt.Verdict.UNKNOWN,
        Attempt.Verdict.VALID, "VAL cannot read the task");
    PlannerSummary s = PlannerSummary.of(List.of(new PlannerRow("u", unchecked, unchecked)));
    assertEquals(0, s.oursSolved());
    assertEquals(0, s.invalidPlans());
    assertEquals(List.of("u"), s.unchecked());
    assertEquals(0, s.exitCode());
  }

  @Test
  void noPlanFromFastDownwardGivesNoRatios() {
    PlannerSummary s = PlannerSummary.of(List.of(
        new PlannerRow("z", solved(1, 2), status(Attempt.Status.ERROR))));
    assertTrue(s.coverageRatio().isEmpty());
    assertTrue(s.medianTimeRatio().isEmpty());
    assertFalse(s.coverageMet());
    assertEquals(0, s.exitCode());
  }
}
