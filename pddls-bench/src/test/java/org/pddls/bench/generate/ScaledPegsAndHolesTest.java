package org.pddls.bench.generate;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.time.Duration;
import java.util.List;
import org.apache.jena.graph.Graph;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.bench.generate.PegsAndHolesGenerator.Rule;
import org.pddls.bench.generate.PegsAndHolesGenerator;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.cp.ConditionalPredicates;
import org.pddls.reasoning.cp.CpResult;
import org.pddls.reasoning.cp.CpSettings;
import org.pddls.reasoning.cp.PredicateSignature;

/**
 * The scaled scenario: the count of established facts equals a plain-Java count; times are printed, not
 * asserted. The pair shape validates N x N tuples: N = 300 and 1000 (a million validations) are in the slow suite.
 */
class ScaledPegsAndHolesTest {

  @ParameterizedTest(name = "{0} rule, N = {1}")
  @CsvSource({"SPARQL, 100", "SPARQL, 300", "SPARQL, 1000", "SHACL_RULE, 100", "SHACL_RULE, 300",
      "SHACL_RULE, 1000", "PAIR_SHAPE, 100"})
  void establishesTheIndependentlyCountedFacts(Rule rule, int n) {
    run(rule, n, CpSettings.DEFAULT);
  }

  @Tag("slow")
  @ParameterizedTest(name = "{0} rule, N = {1}")
  @CsvSource({"PAIR_SHAPE, 300", "PAIR_SHAPE, 1000"})
  void largePairShape(Rule rule, int n) {
    // A million validations at N = 1000 outlast the default 60 s bound of one rule run (N = 300 takes about
    // 14 s): this case measures that cost, so it gets a bound of its own.
    run(rule, n, CpSettings.builder().timeout(Duration.ofMinutes(15)).build());
  }

  private static void run(Rule rule, int n, CpSettings settings) {
    PegsAndHolesGenerator generator = new PegsAndHolesGenerator(n, 42);
    Graph data = generator.knowledge(rule);
    PredicateSignature signature = PredicateSignature.withCandidates(
        PegsAndHolesGenerator.INSERTABLE, List.of(generator.pillars(), generator.holes()));
    long start = System.nanoTime();
    CpResult result = ConditionalPredicates.create(settings).evaluate(data, List.of(signature), ErrorHandler.silent());
    long ms = (System.nanoTime() - start) / 1_000_000;
    System.out.printf("pegs-and-holes %-10s N=%5d: %7d facts in %6d ms (%d triples)%n",
        rule, n, result.facts().size(), ms, data.size());
    assertEquals(generator.expectedInsertable(), result.facts().size());
  }
}
