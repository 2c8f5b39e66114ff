package org.pddls.bench.resolve;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.StringWriter;
import java.nio.file.Path;
import java.util.List;
import org.apache.jena.graph.Node;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFDataMgr;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.pddls.bench.generate.PegsAndHolesGenerator;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.resolver.Resolution;
import org.pddls.resolver.Resolver;

/**
 * The scaled pegs and holes through the resolver: the added facts equal a plain-Java count; prepare and
 * resolve times are printed, not asserted (shared machine).
 */
public class ScaledResolutionTest {

  @ParameterizedTest(name = "N = {0}")
  @ValueSource(ints = {10, 100})
  void addsEveryInsertablePair(int n) {
    run(n);
  }

  @Tag("slow")
  @ParameterizedTest(name = "N = {0}")
  @ValueSource(ints = {300, 1000})
  void addsEveryInsertablePairAtScale(int n) {
    run(n);
  }

  private static void run(int n) {
    PegsAndHolesGenerator g = new PegsAndHolesGenerator(n, 42);
    StringWriter ttl = new StringWriter();
    RDFDataMgr.write(ttl, g.knowledge(PegsAndHolesGenerator.Rule.SPARQL), Lang.NTRIPLES);
    KnowledgeBase kb = KnowledgeBase.builder().add("scaled.nt", ttl.toString(), KnowledgeFormat.N_TRIPLES, null)
        .build(ErrorHandler.silent());
    long t0 = System.nanoTime();
    Resolver resolver = Resolver.builder().knowledge(kb).build(ErrorHandler.silent());
    long t1 = System.nanoTime();
    Resolution r = resolver.resolve(List.of(PddlParser.create().parseDomain(Path.of(System.getProperty("pddls.fixtures"), "scenarios/pegs-and-holes/domain.pddls"), ErrorHandler.silent())),
        problem(g), ErrorHandler.silent());
    long t2 = System.nanoTime();
    System.out.printf("resolve pegs-and-holes N=%5d: %7d facts added, prepare %6d ms, resolve %6d ms%n",
        n, r.addedFacts().size(), (t1 - t0) / 1_000_000, (t2 - t1) / 1_000_000);
    assertEquals(g.expectedInsertable(), r.addedFacts().size());
  }

  public static Problem problem(PegsAndHolesGenerator g) {
    StringBuilder context = new StringBuilder();
    StringBuilder objects = new StringBuilder();
    StringBuilder init = new StringBuilder();
    for (List<Node> items : List.of(g.pillars(), g.holes())) {
      for (Node o : items) {
        String name = o.getURI().substring(o.getURI().lastIndexOf('/') + 1);
        context.append(' ').append(name).append(" - ").append(o.getURI());
        objects.append(' ').append(name).append(items == g.pillars() ? " - pillar" : " - hole");
        init.append(" (available ").append(name).append(')');
      }
    }
    return PddlParser.create().parseProblem("(define (problem scaled) (:domain example-ur5-domain)"
        + " (:context available - uri:cril/action/available" + context + ")"
        + " (:objects" + objects + ") (:init" + init + ") (:goal (not (available Hole_1))))", "scaled.pddls", ErrorHandler.silent());
  }
}
