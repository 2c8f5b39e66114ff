package org.pddls.planner.internal.ground;

import org.pddls.core.testing.CorpusManifest;
import org.pddls.core.testing.CorpusManifest.Pair;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.TestFactory;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.planner.UnsupportedFeatureException;
import org.pddls.planner.internal.task.Condition;
import org.pddls.planner.internal.task.ConditionalEffect;
import org.pddls.planner.internal.task.GroundAction;
import org.pddls.planner.internal.task.GroundAxiom;
import org.pddls.planner.internal.task.GroundTask;

/**
 * Grounds every corpus pair of the planned categories: no error, a consistent task (ids in range, sorted
 * conditions, initial state not contradicting anything), and prints times and counts. The pairs of the
 * other categories must be refused with {@link UnsupportedFeatureException}.
 */
class CorpusGroundingTest {

  static final Set<String> PLANNED =
      Set.of("strips", "typing", "negative-preconditions", "adl", "action-costs", "numeric", "derived-predicates");
  static final Set<String> REFUSED = Set.of("durative", "preferences");

  static List<Pair> pairs() {
    return CorpusManifest.require().pairs();
  }

  /** Domains whose corpus problems take seconds each (tens of thousands of ground actions). */
  static final Set<String> HEAVY = Set.of("agricola-sat18-strips", "folding-sat23-adl", "labyrinth-sat23-adl",
      "caldera-sat18-adl", "ipc-2014--tetris-sequential-satisficing", "snake-sat18-strips",
      "recharging-robots-sat23-adl");

  @TestFactory
  Stream<DynamicTest> plannedCategoriesGround() throws IOException {
    return grounding(pairs().stream().filter(p -> PLANNED.contains(p.category()) && !HEAVY.contains(p.id())));
  }

  @TestFactory
  @Tag("slow")
  Stream<DynamicTest> heavyProblemsGround() throws IOException {
    return grounding(pairs().stream().filter(p -> PLANNED.contains(p.category()) && HEAVY.contains(p.id())));
  }

  private static Stream<DynamicTest> grounding(Stream<Pair> pairs) {
    return pairs
        .map(p -> DynamicTest.dynamicTest(p.id() + " " + p.problem().getFileName(), () -> {
          Domain domain = Pddl.domain(p.domain());
          Problem problem = Pddl.problem(p.problem());
          long start = System.nanoTime();
          Grounding g = Grounder.ground(domain, problem);
          long ms = (System.nanoTime() - start) / 1_000_000;
          GroundTask t = g.task();
          System.out.printf("GROUND\t%s\t%s\t%d ms\t%d facts\t%d vars\t%d actions\tunreachable=%s%n",
              p.id(), p.problem().getFileName(), ms, t.facts().size(), t.numericVariables().size(),
              t.actions().size(), g.unreachableGoals());
          assertConsistent(t);
        }));
  }

  @TestFactory
  Stream<DynamicTest> otherCategoriesAreRefused() throws IOException {
    return pairs().stream().filter(p -> REFUSED.contains(p.category()))
        .map(p -> DynamicTest.dynamicTest(p.id() + " " + p.problem().getFileName(), () -> {
          Domain domain = Pddl.domain(p.domain());
          Problem problem = Pddl.problem(p.problem());
          UnsupportedFeatureException e = org.junit.jupiter.api.Assertions.assertThrows(
              UnsupportedFeatureException.class, () -> Grounder.ground(domain, problem));
          assertTrue(e.getMessage().contains("--planner"), e.getMessage());
        }));
  }

  static void assertConsistent(GroundTask t) {
    int facts = t.facts().size();
    int vars = t.numericVariables().size();
    assertEquals(facts, Set.copyOf(t.facts()).size(), "fact names are unique");
    assertTrue(t.initialFacts().length() <= facts);
    for (GroundAction a : t.actions()) {
      assertCondition(a.precondition(), facts);
      for (ConditionalEffect e : a.effects()) {
        assertCondition(e.condition(), facts);
        assertSortedInRange(e.add(), facts);
        assertSortedInRange(e.delete(), facts);
        e.numeric().forEach(n -> assertTrue(n.variable() >= 0 && n.variable() < vars));
      }
    }
    assertCondition(t.goal(), facts);
    for (GroundAxiom axiom : t.axioms()) {
      assertTrue(axiom.head() >= 0 && axiom.head() < facts, "axiom head in range");
      assertCondition(axiom.condition(), facts);
      assertFalse(t.initialFacts().get(axiom.head()), "derived facts are not part of the initial state");
    }
    for (int f = t.initialFacts().nextSetBit(0); f >= 0; f = t.initialFacts().nextSetBit(f + 1)) {
      assertFalse(t.facts().get(f).startsWith("(pddls-"), "auxiliary facts are false initially");
    }
    for (double v : t.initialValues()) {
      assertFalse(Double.isInfinite(v), "initial values are numbers or undefined");
    }
  }

  static void assertCondition(Condition c, int facts) {
    assertSortedInRange(c.positive(), facts);
    assertSortedInRange(c.negative(), facts);
    for (int p : c.positive()) {
      assertTrue(java.util.Arrays.binarySearch(c.negative(), p) < 0, "a condition requires and forbids a fact");
    }
  }

  static void assertSortedInRange(int[] ids, int size) {
    for (int i = 0; i < ids.length; i++) {
      assertTrue(ids[i] >= 0 && ids[i] < size, "id in range");
      assertTrue(i == 0 || ids[i - 1] < ids[i], "sorted and without duplicates");
    }
  }
}
