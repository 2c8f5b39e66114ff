package org.pddls.bench.timing;

import org.pddls.reasoning.KnowledgeReasoner;
import org.pddls.reasoning.ReasoningRequest;
import org.pddls.reasoning.ReasoningResult;
import org.pddls.reasoning.ReasoningSettings;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.StringWriter;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.apache.jena.graph.Graph;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFDataMgr;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.pddls.bench.generate.PegsAndHolesGenerator;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.cp.PredicateSignature;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.owl.OwlInferences;
import org.pddls.reasoning.owl.OwlReasoner;
import org.pddls.reasoning.owl.ReasonerSettings;

/**
 * The figures of pddls-reasoning/README.md "Figures": HermiT load + classify + realize for 1k and 10k
 * individuals, and OWL (HermiT) → CP → OWL (HermiT) on the scaled pegs-and-holes scenario. Tagged slow and
 * bench, so never part of the default build; prints a table at the end:
 *
 * <pre>
 * mvn -B -q -Dpddls.target=target-ask -pl pddls-reasoning -am test -Pslow -Dgroups=bench \
 *     -Dtest='org/pddls/reasoning/bench/**' -Dsurefire.failIfNoSpecifiedTests=false
 * </pre>
 */
@Tag("slow")
@Tag("bench")
class ReasoningBenchmark {

  private static final String ST = "http://example.org/stacking#";
  private static final List<String> ROWS = new ArrayList<>();

  @Test
  void owlLoadClassifyRealize() {
    for (int n : new int[] {1_000, 10_000}) {
      long t0 = System.nanoTime();
      KnowledgeBase kb = KnowledgeBase.builder()
          .add(stackingOntology())
          .add("scene-" + n + ".ttl", scene(n), KnowledgeFormat.TURTLE, null)
          .build(ErrorHandler.silent());
      long t1 = System.nanoTime();
      // Property assertions off: the top-chain property of the stacking ontology has n² instances.
      OwlInferences owl = OwlReasoner.create(ReasonerSettings.builder().propertyAssertions(false)
          .timeout(Duration.ofMinutes(10)).build()).prepare(kb);
      long t2 = System.nanoTime();
      Map<String, Duration> t = owl.timings();
      ROWS.add(String.format(Locale.ROOT,
          "| OWL | %,d individuals (%,d triples) | load %s | bridge %s, load %s, consistency %s, classify %s,"
              + " realize %s | total %s |",
          n, kb.graph().size(), s(t1 - t0), s(t.get("bridge")), s(t.get("load")), s(t.get("consistency")),
          s(t.get("classify")), s(t.get("realize")), s(t2 - t0)));
    }
  }

  @Test
  void pegsAndHolesThroughTheHermitPipeline() {
    for (PegsAndHolesGenerator.Rule rule :
        List.of(PegsAndHolesGenerator.Rule.SPARQL, PegsAndHolesGenerator.Rule.SHACL_RULE)) {
      for (int n : new int[] {100, 300, 1000}) {
        PegsAndHolesGenerator gen = new PegsAndHolesGenerator(n, 42);
        long t0 = System.nanoTime();
        KnowledgeBase kb = KnowledgeBase.builder()
            .add("pegs-" + n + ".nt", ntriples(gen.knowledge(rule)), KnowledgeFormat.N_TRIPLES, null)
            .build(ErrorHandler.silent());
        long t1 = System.nanoTime();
        KnowledgeReasoner reasoner = KnowledgeReasoner.builder().knowledge(kb)
            .settings(ReasoningSettings.builder().owl(ReasonerSettings.builder()
                .timeout(Duration.ofMinutes(10)).checkProfile(false).build()).build())
            .build(ErrorHandler.silent());
        long t2 = System.nanoTime();
        ReasoningResult r = reasoner.reason(ReasoningRequest.builder()
            .signatures(List.of(PredicateSignature.of(PegsAndHolesGenerator.INSERTABLE, 2))).build(),
            ErrorHandler.silent());
        long t3 = System.nanoTime();
        assertEquals(gen.expectedInsertable(), r.facts().size(), rule + " N=" + n);
        ROWS.add(String.format(Locale.ROOT,
            "| CP %s | N = %,d (%,d facts) | load %s | prepare HermiT %s | OWL → CP → OWL %s (%,d triples added) |",
            rule, n, r.facts().size(), s(t1 - t0), s(t2 - t1), s(t3 - t2), r.added().size()));
      }
    }
  }

  @AfterAll
  static void printTable() {
    System.out.println("| step | size | knowledge base | reasoning | result |");
    System.out.println("|---|---|---|---|---|");
    ROWS.forEach(System.out::println);
    assertTrue(!ROWS.isEmpty());
  }

  /** {@code n} things on a table, one in ten a pyramid, each on the next (sequentially numbered IRIs). */
  private static String scene(int n) {
    StringBuilder sb = new StringBuilder("@prefix st: <" + ST + "> .\n");
    for (int i = 1; i <= n; i++) {
      sb.append("st:thing").append(i).append(" a ").append(i % 10 == 0 ? "st:Pyramid" : "st:Object");
      sb.append(i < n ? " ; st:on st:thing" + (i + 1) : "").append(" .\n");
    }
    return sb.toString();
  }

  private static String ntriples(Graph g) {
    StringWriter w = new StringWriter();
    RDFDataMgr.write(w, g, Lang.NTRIPLES);
    return w.toString();
  }

  private static Path stackingOntology() {
    String fixtures = System.getProperty("pddls.fixtures");
    Path root = fixtures != null ? Paths.get(fixtures).getParent().getParent().getParent() : Paths.get("..");
    return root.resolve("ontologies/examples/stacking.ttl");
  }

  private static String s(long nanos) {
    return String.format(Locale.ROOT, "%.1f s", nanos / 1e9);
  }

  private static String s(Duration d) {
    return d == null ? "-" : s(d.toNanos());
  }
}
