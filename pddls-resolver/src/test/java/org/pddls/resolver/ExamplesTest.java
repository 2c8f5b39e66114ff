package org.pddls.resolver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.pddls.resolver.Inputs.added;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.Comparison;
import org.pddls.core.model.Domain;
import org.pddls.core.model.FluentAssignment;
import org.pddls.core.model.Problem;
import org.pddls.core.write.PddlWriter;
import org.pddls.core.write.WriterSettings;
import org.pddls.reasoning.pipeline.Provenance;

/** The paper's examples and IBM's demo2 inputs, resolved end to end. */
class ExamplesTest {

  private static final Path PEER = Path.of(System.getProperty("pddls.peer", "../../shared/peer/ibm-pddls-demo2"));

  @Test
  void peerDemo2AddsExactlyIbmsTwoFactsWarnsAndKeepsTheNumericParts() throws Exception {
    Assumptions.assumeTrue(Files.isDirectory(PEER), "IBM's demo2 inputs are absent: " + PEER);
    Domain domain = Inputs.domain(PEER.resolve("demo2_domain.pddls"));
    Problem problem = Inputs.problem(PEER.resolve("demo2_problem.pddls"));
    List<Diagnostic> seen = new ArrayList<>();
    Resolution r = Inputs.resolver(Inputs.kb(PEER.resolve("hole_onto.ttl"), PEER.resolve("objects.ttl")))
        .resolve(List.of(domain), problem, seen::add);

    assertEquals(List.of("(insertable CylindricalPillar_1 CylindricalHole_4)",
        "(insertable TriangularPillar_2 TriangularHole_5)"), added(r));
    assertTrue(r.addedFacts().stream().allMatch(f -> f.provenance() instanceof Provenance.Established),
        r.addedFacts().toString());
    assertTrue(r.addedFacts().stream().noneMatch(AddedFact::dynamic), "no action changes insertable");
    assertTrue(seen.stream().anyMatch(d -> d.code().equals("cp-missing-shape")), seen.toString());
    assertEquals(domain.functions(), r.domain().functions());
    assertEquals(2, r.problem().init().stream().filter(FluentAssignment.class::isInstance).count());
    String text = PddlWriter.create(WriterSettings.PLAIN_PDDL).write(r.problem());
    assertTrue(text.contains("(= (number-of-pillars-inserted) (number-of-pillars-to-insert))"), text);
    assertTrue(PddlWriter.create(WriterSettings.PLAIN_PDDL).write(r.domain())
        .contains("(increase (number-of-pillars-inserted) 1)"));
    assertEquals(problem.init(), r.problem().init().subList(0, problem.init().size()), "own init first, unchanged");
    Inputs.assertPlainAndValid(r);
  }

  @Test
  void pegsAndHolesAddsTheInsertableFact() throws Exception {
    Resolution r = Inputs.resolver(Inputs.kb(Inputs.example("pegs-and-holes.ttl"),
            Inputs.example("pegs-and-holes-objects.ttl")))
        .resolve(List.of(Inputs.domain(Inputs.scenario("pegs-and-holes", "domain.pddls"))),
            Inputs.problem(Inputs.scenario("pegs-and-holes", "problem.pddls")), null);
    assertEquals(List.of("(insertable CylindricalPillar_1 CylindricalHole_4)"), added(r));
    assertEquals(new Provenance.Established("uri:cril/action/insertable", "uri:cril/action/insertable sparql #1", 1),
        r.addedFacts().get(0).provenance());
    assertEquals(List.of("uri:cril/demo2/CylindricalPillar_1", "uri:cril/demo2/CylindricalHole_4"),
        r.addedFacts().get(0).argumentIris());
    assertEquals(false, r.domain().requirements().contains(":semantics"));
    Inputs.assertPlainAndValid(r);
  }

  @Test
  void stackingAddsCannotBeOnTopOfThePyramid() throws Exception {
    Resolution r = Inputs.resolver(Inputs.kb(Inputs.example("stacking.ttl")))
        .resolve(List.of(Inputs.domain(Inputs.scenario("stacking", "domain.pddls"))),
            Inputs.problem(Inputs.scenario("stacking", "problem.pddls")), null);
    assertEquals(List.of("(cannot-be-on-top-of book pyramid)", "(cannot-be-on-top-of box pyramid)",
        "(cannot-be-on-top-of pyramid pyramid)"), added(r));
    assertTrue(r.addedFacts().stream().allMatch(f -> f.provenance() instanceof Provenance.Inferred));
    assertTrue(r.problem().goal() != null && !(r.problem().goal() instanceof Comparison));
    Inputs.assertPlainAndValid(r);
  }
}
