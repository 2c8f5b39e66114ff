package org.pddls.bench.resolve;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.pddls.bench.Samples;

/** A run whose facts differ from the expected ones fails its row, naming what is missing and what is extra. */
class ResolveRowTest {

  private static final ResolveCase CASE = new ResolveCase("c", 1, List.of(Path.of("d")), Path.of("p"),
      List.of(Path.of("k")), Set.of(List.of("insertable", "Pillar_1", "Hole_1")), "test");

  @Test
  void aMissingAndAnExtraFactFailTheRow() {
    WarmResolve.Result warm = new WarmResolve.Result(1, new Samples(new double[] {1}),
        Set.of(List.of("insertable", "Pillar_1", "Hole_2")));
    ResolveRow row = ResolveRow.of(CASE, List.of(), List.of(), warm);
    assertFalse(row.ok());
    assertTrue(row.failure().contains("1 missing [(insertable Pillar_1 Hole_1)]")
        && row.failure().contains("1 unexpected [(insertable Pillar_1 Hole_2)]"), row.failure());
  }

  @Test
  void aFailedColdRunFailsTheRowEvenIfWarmIsRight() {
    ColdRun.Result crashed = new ColdRun.Result(1e9, 1000, 2, Set.of(), "problem.pddls:1:1: error: bad\n");
    WarmResolve.Result warm = new WarmResolve.Result(1, new Samples(new double[] {1}), CASE.expected());
    ResolveRow row = ResolveRow.of(CASE, List.of(crashed), List.of(), warm);
    assertFalse(row.ok());
    assertTrue(row.failure().startsWith("cold run exited 2"), row.failure());
  }
}
