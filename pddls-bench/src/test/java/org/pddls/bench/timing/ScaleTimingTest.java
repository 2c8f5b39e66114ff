package org.pddls.bench.timing;

import static org.junit.jupiter.api.Assertions.assertTrue;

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
import org.pddls.reasoning.owl.Stacking;

/** Prints (does not assert) load + classify + realize times of generated scenes. */
@Tag("slow")
class ScaleTimingTest {

  @Test
  void thousandIndividuals() {
    run(1_000, false);
  }

  /** All object property assertions among all 1000: |individuals| x |properties| HermiT questions. */
  @Test
  @Tag("slow")
  void thousandIndividualsAllPairs() {
    run(1_000, true);
  }

  @Test
  @Tag("slow")
  void tenThousandIndividuals() {
    run(10_000, false);
  }

  private static void run(int n, boolean allPairs) {
    long t0 = System.nanoTime();
    KnowledgeBase kb = KnowledgeBase.builder()
        .add(Stacking.ontology())
        .add("scene-" + n + ".ttl", Generated.scene(n), KnowledgeFormat.TURTLE, null)
        .build(ErrorHandler.silent());
    long t1 = System.nanoTime();
    // At 10k the top-chain property has 10M instances: enumerating them (all individuals) is beyond the 60 s
    // timeout, but a few individuals' pairs are decided one by one (PairQuestionsTimingTest).
    boolean pairs10k = n < 10_000 || !allPairs;
    OwlInferences owl = OwlReasoner.create(ReasonerSettings.builder().propertyAssertions(pairs10k).build()).prepare(kb);
    long t2 = System.nanoTime();
    Graph types = allPairs ? owl.inferred() : owl.infer(null, List.of(Stacking.ST + "obj5"));
    long t3 = System.nanoTime();
    List<String> few = List.of(Stacking.ST + "obj1", Stacking.ST + "obj10", Stacking.ST + "obj2");
    Graph pairs = owl.infer(null, few);
    long t4 = System.nanoTime();
    System.out.printf(
        "[owl-scale] n=%d triples=%d load=%d ms prepare=%d ms %s inferred(%s)=%d ms (%d triples) "
            + "infer(3 individuals, all properties)=%d ms (%d triples)%n",
        n, kb.graph().size(), ms(t1 - t0), ms(t2 - t1), owl.timings(), allPairs ? "all individuals" : "1 individual", ms(t3 - t2), types.size(), ms(t4 - t3), pairs.size());
    assertTrue(!pairs10k || pairs.contains(Stacking.cannot("obj1", "obj10")));
    assertTrue(types.size() > 0 || !allPairs);
  }

  private static long ms(long nanos) {
    return nanos / 1_000_000;
  }
}
