package org.pddls.bench.timing;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.List;
import org.apache.jena.graph.Graph;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.owl.Generated;
import org.pddls.reasoning.owl.OwlInferences;
import org.pddls.reasoning.owl.OwlReasoner;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.pddls.reasoning.owl.ReasoningTimeoutException;
import org.pddls.reasoning.owl.Stacking;

/**
 * Prints (does not assert) the time of the first {@code infer} for 3 individuals of a generated stacking scene
 * whose top-chain property {@code cannotBeOnTopOf} has n² instances: pair by pair (the default) and by
 * enumeration ({@code maxPairQuestions(0)}, the former strategy). The answers are asserted, and equal.
 */
@Tag("slow")
class PairQuestionsTimingTest {

  private static final List<String> FEW =
      List.of(Stacking.ST + "obj1", Stacking.ST + "obj10", Stacking.ST + "obj2");

  @Test
  void pairwiseAtOneThousand() {
    Graph pairwise = firstInfer(1_000, ReasonerSettings.builder());
    Graph enumerated = firstInfer(1_000, ReasonerSettings.builder().maxPairQuestions(0));
    assertTrue(pairwise.isIsomorphicWith(enumerated), "both strategies give the same triples");
  }

  @Test
  void askingForOnePropertyOnlyGivesItsAssertionsOnly() {
    KnowledgeBase kb = scene(50);
    OwlInferences owl = OwlReasoner.create(ReasonerSettings.builder().checkProfile(false).build()).prepare(kb);
    Graph g = owl.infer(null, FEW, List.of(Stacking.ST + "on"));
    assertFalse(g.contains(Stacking.cannot("obj1", "obj10")), "cannotBeOnTopOf was not asked for");
    assertTrue(g.contains(Stacking.type("obj10", "SharpHeadObject")), "types are not restricted");
  }

  @Test
  @Tag("slow")
  void pairwiseAtTenThousand() {
    firstInfer(10_000, ReasonerSettings.builder());
    firstInfer(10_000, ReasonerSettings.builder().maxPairQuestions(0).timeout(Duration.ofMinutes(3)));
  }

  private static KnowledgeBase scene(int n) {
    return KnowledgeBase.builder()
        .add(Stacking.ontology())
        .add("scene-" + n + ".ttl", Generated.scene(n), KnowledgeFormat.TURTLE, null)
        .build(ErrorHandler.silent());
  }

  private static Graph firstInfer(int n, ReasonerSettings.Builder settings) {
    ReasonerSettings s = settings.checkProfile(false).build();
    OwlInferences owl = OwlReasoner.create(s).prepare(scene(n));
    String strategy = s.maxPairQuestions() == 0 ? "enumeration" : "pairwise";
    long t0 = System.nanoTime();
    Graph g;
    try {
      g = owl.infer(null, FEW);
    } catch (ReasoningTimeoutException e) {
      System.out.printf("[owl-pairs] n=%d %s: first infer(3 individuals) > %d s (timeout)%n", n, strategy,
          s.timeout().toSeconds());
      return null;
    }
    long t1 = System.nanoTime();
    System.out.printf("[owl-pairs] n=%d %s: first infer(3 individuals, all properties) = %d ms (%d triples)%n",
        n, strategy, (t1 - t0) / 1_000_000, g.size());
    assertTrue(g.contains(Stacking.cannot("obj1", "obj10")), "obj10 is a pyramid");
    assertTrue(g.contains(Stacking.cannot("obj10", "obj10")), "a pyramid is an object too");
    assertFalse(g.contains(Stacking.cannot("obj1", "obj2")), "obj2 is no pyramid");
    return g;
  }
}
