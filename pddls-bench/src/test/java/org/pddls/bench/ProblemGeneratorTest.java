package org.pddls.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/** The generated problems are valid PDDL with exactly the requested init atoms, for both parsers. */
class ProblemGeneratorTest {

  private static final int ATOMS = 2_000;

  @TempDir Path dir;

  @ParameterizedTest
  @EnumSource(ProblemShape.class)
  void pddl4jReadsEveryRequestedAtom(ProblemShape shape) throws Exception {
    BenchCase c = new ProblemGenerator(dir).generate(shape, ATOMS);
    ParserContender pddl4j = new Pddl4jContender();
    assertEquals(ATOMS, pddl4j.initAtoms(pddl4j.parse(c)));
  }

  @ParameterizedTest
  @EnumSource(ProblemShape.class)
  void oursReadsEveryRequestedAtom(ProblemShape shape) throws Exception {
    BenchCase c = new ProblemGenerator(dir).generate(shape, ATOMS);
    ParserContender ours = PddlsContender.parseAndCheck();
    assertEquals(ATOMS, ours.initAtoms(ours.parse(c)));
  }
}
