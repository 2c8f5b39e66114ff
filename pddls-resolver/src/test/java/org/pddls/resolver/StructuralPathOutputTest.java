package org.pddls.resolver;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.write.PddlWriter;
import org.pddls.core.write.WriterSettings;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.owl.ReasonerSettings;

/**
 * End to end, the resolution on the structural path (the default, taken where the knowledge allows) and on
 * HermiT ({@code structural(false)}) write the same domain, problem and resolution report, byte for byte, and
 * give the same diagnostics: for IBM's demo2 (answered structurally), the paper's examples and a scene whose
 * knowledge is all in the fragment.
 */
class StructuralPathOutputTest {

  private static final Path PEER = Path.of(System.getProperty("pddls.peer", "../../shared/peer/ibm-pddls-demo2"));

  static Stream<Arguments> cases() {
    return Stream.of(
        Arguments.of("IBM demo2", List.of(PEER.resolve("hole_onto.ttl"), PEER.resolve("objects.ttl")),
            PEER.resolve("demo2_domain.pddls"), PEER.resolve("demo2_problem.pddls")),
        Arguments.of("pegs-and-holes", List.of(Inputs.example("pegs-and-holes.ttl"),
            Inputs.example("pegs-and-holes-objects.ttl")), Inputs.scenario("pegs-and-holes", "domain.pddls"),
            Inputs.scenario("pegs-and-holes", "problem.pddls")),
        Arguments.of("stacking", List.of(Inputs.example("stacking.ttl")),
            Inputs.scenario("stacking", "domain.pddls"), Inputs.scenario("stacking", "problem.pddls")),
        Arguments.of("pegs-and-holes objects only", List.of(Inputs.example("pegs-and-holes-objects.ttl")),
            Inputs.scenario("pegs-and-holes", "domain.pddls"), Inputs.scenario("pegs-and-holes", "problem.pddls")));
  }

  @ParameterizedTest(name = "{0}")
  @MethodSource("cases")
  void bothPathsWriteTheSameFiles(String name, List<Path> knowledge, Path domain, Path problem) throws Exception {
    for (Path p : knowledge) {
      Assumptions.assumeTrue(Files.isReadable(p), "absent: " + p);
    }
    assertEquals(outputs(knowledge, domain, problem, ReasonerSettings.builder().structural(false).build()),
        outputs(knowledge, domain, problem, ReasonerSettings.DEFAULT), name);
  }

  private static List<String> outputs(List<Path> knowledge, Path domain, Path problem, ReasonerSettings owl) {
    KnowledgeBase kb = KnowledgeBase.builder().addAll(knowledge).build(ErrorHandler.silent());
    List<String> out = new ArrayList<>();
    List<Diagnostic> seen = new ArrayList<>();
    Resolver resolver = Resolver.builder().knowledge(kb)
        .settings(ResolverSettings.builder().reasoner(owl).build()).build(seen::add);
    try {
      Resolution r = resolver.resolve(List.of(Inputs.domain(domain)), Inputs.problem(problem), seen::add);
      out.add(PddlWriter.create(WriterSettings.PLAIN_PDDL).write(r.domain()));
      out.add(PddlWriter.create(WriterSettings.PLAIN_PDDL).write(r.problem()));
      out.add(ResolutionReport.of(r).jsonLd());
      out.addAll(ResolutionReport.of(r).summary());
    } catch (RuntimeException e) {
      out.add(e.getClass().getName() + ": " + e.getMessage());
    }
    seen.forEach(d -> out.add(d.format()));
    return out;
  }
}
