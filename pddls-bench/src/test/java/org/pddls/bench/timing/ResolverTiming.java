package org.pddls.bench.timing;

import java.io.StringWriter;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFDataMgr;
import org.pddls.bench.generate.PegsAndHolesGenerator;
import org.pddls.bench.resolve.ScaledResolutionTest;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.reasoning.cp.CpSettings;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.pipeline.PipelineSettings;
import org.pddls.resolver.Inputs;
import org.pddls.resolver.Resolution;
import org.pddls.resolver.Resolver;
import org.pddls.resolver.ResolverSettings;

/**
 * A measuring tool, not a test: the scaled pegs and holes per N (build, first resolve, and the best of a few
 * more resolves on the same resolver), and the paper's examples warm (p50/p95 of repeated resolves on one
 * resolver after warm-up). Run from the module's test classpath with {@code -Dpddls.fixtures=...}:
 * {@code java org.pddls.resolver.ResolverTiming scaled 100 300 1000 3000} or {@code ... warm 200}. Debug
 * logging of {@code org.pddls} (slf4j-simple) shows the phases.
 */
public final class ResolverTiming {

  private static final java.lang.management.ThreadMXBean CPU =
      java.lang.management.ManagementFactory.getThreadMXBean();

  private ResolverTiming() {}

  public static void main(String[] args) {
    if (args.length > 0 && args[0].equals("warm")) {
      int repeats = args.length > 1 ? Integer.parseInt(args[1]) : 200;
      warm("pegs-and-holes", Inputs.kb(Inputs.example("pegs-and-holes.ttl"),
          Inputs.example("pegs-and-holes-objects.ttl")), repeats);
      warm("stacking", Inputs.kb(Inputs.example("stacking.ttl")), repeats);
      return;
    }
    int again = Integer.getInteger("repeats", 0);
    for (int i = 1; i < args.length; i++) {
      scaled(Integer.parseInt(args[i]), again);
    }
  }

  private static void scaled(int n, int again) {
    PegsAndHolesGenerator g = new PegsAndHolesGenerator(n, 42);
    StringWriter nt = new StringWriter();
    RDFDataMgr.write(nt, g.knowledge(PegsAndHolesGenerator.Rule.SPARQL), Lang.NTRIPLES);
    long t0 = System.nanoTime();
    KnowledgeBase kb = KnowledgeBase.builder().add("scaled.nt", nt.toString(), KnowledgeFormat.N_TRIPLES, null)
        .build(ErrorHandler.silent());
    long t1 = System.nanoTime();
    // N = 3000 establishes 1.6 million facts: more than the default result cap.
    ResolverSettings settings = ResolverSettings.builder().pipeline(PipelineSettings.builder()
        .cp(CpSettings.builder().maxResults(10_000_000).timeout(java.time.Duration.ofMinutes(10)).build()).build()).build();
    Resolver resolver = Resolver.builder().knowledge(kb).settings(settings).build(ErrorHandler.silent());
    long t2 = System.nanoTime();
    Domain domain = Inputs.domain(Inputs.scenario("pegs-and-holes", "domain.pddls"));
    Problem problem = ScaledResolutionTest.problem(g);
    long t3 = System.nanoTime();
    long c3 = CPU.getCurrentThreadCpuTime();
    Resolution r = resolver.resolve(List.of(domain), problem, ErrorHandler.silent());
    long t4 = System.nanoTime();
    long c4 = CPU.getCurrentThreadCpuTime();
    long best = Long.MAX_VALUE;
    long bestCpu = Long.MAX_VALUE;
    for (int i = 0; i < again; i++) {
      long s = System.nanoTime();
      long c = CPU.getCurrentThreadCpuTime();
      resolver.resolve(List.of(domain), problem, ErrorHandler.silent());
      best = Math.min(best, System.nanoTime() - s);
      bestCpu = Math.min(bestCpu, CPU.getCurrentThreadCpuTime() - c);
    }
    System.out.printf("N=%5d: %7d facts (expected %7d); kb %5d ms, build %5d ms, resolve %5d ms (cpu %5d ms), total %5d ms%s%n",
        n, r.addedFacts().size(), g.expectedInsertable(), ms(t1 - t0), ms(t2 - t1), ms(t4 - t3), ms(c4 - c3),
        ms(t2 - t0 + t4 - t3), again > 0 ? ", again best " + ms(best) + " ms (cpu " + ms(bestCpu) + " ms)" : "");
  }

  private static void warm(String scenario, KnowledgeBase kb, int repeats) {
    Resolver resolver = Resolver.builder().knowledge(kb).build(ErrorHandler.silent());
    List<Domain> domains = List.of(Inputs.domain(Inputs.scenario(scenario, "domain.pddls")));
    Problem problem = Inputs.problem(Inputs.scenario(scenario, "problem.pddls"));
    for (int i = 0; i < Math.max(50, repeats / 2); i++) {
      resolver.resolve(domains, problem, ErrorHandler.silent());
    }
    List<Long> micros = new ArrayList<>();
    for (int i = 0; i < repeats; i++) {
      long s = System.nanoTime();
      resolver.resolve(domains, problem, ErrorHandler.silent());
      micros.add((System.nanoTime() - s) / 1000);
    }
    Collections.sort(micros);
    System.out.printf("warm %-15s: p50 %7.2f ms, p95 %7.2f ms, min %7.2f ms (%d resolves)%n", scenario,
        micros.get(repeats / 2) / 1000.0, micros.get(repeats * 95 / 100) / 1000.0, micros.get(0) / 1000.0, repeats);
  }

  private static long ms(long nanos) {
    return nanos / 1_000_000;
  }
}
