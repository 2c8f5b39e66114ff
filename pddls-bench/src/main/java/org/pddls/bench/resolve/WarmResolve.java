package org.pddls.bench.resolve;

import java.time.Duration;
import java.util.List;
import java.util.Set;
import org.pddls.bench.Harness;
import org.pddls.bench.Samples;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;
import org.pddls.reasoning.cp.CpSettings;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.pipeline.PipelineSettings;
import org.pddls.resolver.Resolution;
import org.pddls.resolver.Resolver;
import org.pddls.resolver.ResolverSettings;

/**
 * The library as a control loop uses it: knowledge loaded and a {@link Resolver} built once (timed as
 * "prepare"), then {@code resolve()} on the same parsed domain and problem again and again, sampled by the
 * {@link Harness} after its warm-up. The facts of the last resolution are kept for the check.
 */
final class WarmResolve {

  /** Preparation time (knowledge + HermiT), resolve latencies, and the facts one resolution added. */
  record Result(double prepareNanos, Samples resolve, Set<List<String>> facts) {}

  private final Harness harness;
  private final long budgetMillis;
  private final ResolverSettings settings;

  /**
   * {@code maxRuleResults}: the most facts one rule may give (the CLI keeps the library's default, 1,000,000,
   * which N=3000's 1.6 M pairs exceed); rules get 10 minutes instead of the CLI's 60 s default.
   */
  WarmResolve(Harness harness, long budgetMillis, long maxRuleResults) {
    this.harness = harness;
    this.budgetMillis = budgetMillis;
    this.settings = ResolverSettings.builder()
        .pipeline(PipelineSettings.builder()
            .cp(CpSettings.builder().maxResults(maxRuleResults).timeout(Duration.ofMinutes(10)).build())
            .build())
        .build();
  }

  Result run(ResolveCase c) throws Exception {
    PddlParser parser = PddlParser.create();
    List<Domain> domains = c.domains().stream().map(d -> parser.parseDomain(d, ErrorHandler.silent())).toList();
    Problem problem = parser.parseProblem(c.problem(), ErrorHandler.silent());
    long start = System.nanoTime();
    KnowledgeBase kb = KnowledgeBase.builder().addAll(c.knowledge()).build(ErrorHandler.silent());
    Resolver resolver = Resolver.builder().knowledge(kb).settings(settings).build(ErrorHandler.silent());
    double prepare = System.nanoTime() - start;
    Resolution[] last = new Resolution[1];
    Samples samples = harness.sample(() -> last[0] = resolver.resolve(domains, problem, ErrorHandler.silent()),
        budgetMillis, 3);
    return new Result(prepare, samples, AddedFacts.of(last[0]));
  }
}
