package org.pddls.reasoning.pipeline;

import org.pddls.reasoning.pipeline.internal.Materializers;
import org.pddls.reasoning.pipeline.internal.PipelineResult;
import org.pddls.reasoning.pipeline.internal.ReasoningPipeline;
import org.pddls.reasoning.pipeline.internal.AssertedGraph;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.pddls.reasoning.cp.TestKnowledge.demo2;
import static org.pddls.reasoning.cp.TestKnowledge.iri;

import java.util.List;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.RDF;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.cp.PredicateSignature;
import org.pddls.reasoning.cp.TestKnowledge;

/** OWL → CP → OWL over the example knowledge, and the fixpoint option. */
class ReasoningPipelineTest {

  private static final Triple INSERTABLE = Triple.create(
      demo2("CylindricalPillar_1"), iri(TestKnowledge.INSERTABLE), demo2("CylindricalHole_4"));

  private static PipelineResult pegsAndHoles() {
    return ReasoningPipeline.create(Materializers.jenaOwlMicro()).run(List.of(
            new AssertedGraph("pegs-and-holes.ttl", TestKnowledge.load(TestKnowledge.example("pegs-and-holes.ttl"))),
            new AssertedGraph("objects.ttl", TestKnowledge.load(TestKnowledge.example("pegs-and-holes-objects.ttl")))),
        List.of(PredicateSignature.of(TestKnowledge.INSERTABLE, 2)), ErrorHandler.silent());
  }

  @Test
  void establishesTheFactOverInferredTriplesAndRecordsTheRule() {
    PipelineResult r = pegsAndHoles();
    assertEquals(List.of(INSERTABLE), r.established());
    assertEquals(new Provenance.Established(TestKnowledge.INSERTABLE, TestKnowledge.INSERTABLE + " sparql #1", 1),
        r.provenanceOf(INSERTABLE).orElseThrow());
    // The rule needed OWL: the section shape is inferred from an owl:hasValue restriction, before CP.
    Triple shape = Triple.create(demo2("CylindricalPillar_1"), iri(TestKnowledge.SHAPES + "sectionShape"),
        iri(TestKnowledge.SHAPES + "Circle"));
    assertEquals(new Provenance.Inferred("Jena OWL micro", 0), r.provenanceOf(shape).orElseThrow());
    assertEquals(1, r.rounds());
  }

  @Test
  void theSecondOwlStepPropagatesTheEstablishedFact() {
    PipelineResult r = pegsAndHoles();
    Provenance round1 = new Provenance.Inferred("Jena OWL micro", 1);
    assertEquals(round1, r.provenanceOf(Triple.create(demo2("CylindricalHole_4"),
        iri(TestKnowledge.SHAPES + "accepts"), demo2("CylindricalPillar_1"))).orElse(null), "inverse");
    assertEquals(round1, r.provenanceOf(Triple.create(demo2("CylindricalPillar_1"),
        iri(TestKnowledge.SHAPES + "fitsInto"), demo2("CylindricalHole_4"))).orElse(null), "super-property");
    Triple asserted = Triple.create(demo2("CylindricalHole_4"), RDF.type.asNode(),
        iri(TestKnowledge.SHAPES + "CylindricalHole"));
    assertEquals(new Provenance.Asserted(List.of("objects.ttl")), r.provenanceOf(asserted).orElseThrow());
    assertTrue(!r.added().contains(asserted) && r.graph().contains(asserted));
  }

  @Test
  void iteratesToAFixpointWhenAsked() {
    AssertedGraph kb = new AssertedGraph("two-rounds.ttl",
        TestKnowledge.load(TestKnowledge.resource("pipeline/two-rounds.ttl")));
    Triple reachable = Triple.create(iri("urn:ex:a"), iri("urn:ex:reachable"), iri("urn:ex:b"));
    PipelineResult once = ReasoningPipeline.create(Materializers.jenaRdfs())
        .run(List.of(kb), List.of(), ErrorHandler.silent());
    assertEquals(false, once.graph().contains(reachable), "the paper's equation: one CP round");
    PipelineResult iterated = ReasoningPipeline.create(Materializers.jenaRdfs(),
        PipelineSettings.builder().untilFixpoint(true).build()).run(List.of(kb), List.of(), ErrorHandler.silent());
    assertEquals(new Provenance.Established("urn:ex:reachable", "urn:ex:reachable sparql #1", 2),
        iterated.provenanceOf(reachable).orElseThrow());
    assertEquals(true, iterated.fixpoint());
    assertEquals(3, iterated.rounds(), "round 3 establishes nothing new");
  }

  @Test
  void theRoundBoundStopsRulesThatMintNodes() {
    AssertedGraph kb = new AssertedGraph("minting.ttl",
        TestKnowledge.load(TestKnowledge.resource("pipeline/minting.ttl")));
    PipelineResult r = ReasoningPipeline.create(Materializers.none(),
        PipelineSettings.builder().untilFixpoint(true).maxRounds(4).build()).run(List.of(kb), List.of(),
        ErrorHandler.silent());
    assertEquals(4, r.rounds());
    assertEquals(false, r.fixpoint());
    assertEquals("cp-no-fixpoint", r.warnings().get(r.warnings().size() - 1).code());
  }

  /** A predicate with rules in two files: a rule's error names the file that states that rule, not the first read. */
  @Test
  void aRuleErrorNamesTheSourceStatingIt() {
    AssertedGraph first = new AssertedGraph("first.ttl", TestKnowledge.turtle(
        "<urn:ex:p> <uri:pddls#establishedWith> \"SELECT ?x ?y WHERE { ?x <urn:ex:q> ?y }\"@sparql ."));
    AssertedGraph second = new AssertedGraph("second.ttl", TestKnowledge.turtle(
        "<urn:ex:p> <uri:pddls#establishedWith> \"SELECT ?x ?y WHERE { ?x ?q ?y FILTER (<java:Evil>(?x)) }\"@sparql ."));
    List<org.pddls.core.diag.Diagnostic> seen = new java.util.ArrayList<>();
    try {
      ReasoningPipeline.create(Materializers.jenaRdfs()).run(List.of(first, second),
          List.of(PredicateSignature.of("urn:ex:p", 2)), seen::add);
    } catch (org.pddls.core.diag.InputException e) {
      // the refusal is reported to the handler too
    }
    org.pddls.core.diag.Diagnostic refusal = seen.stream().filter(d -> d.code().equals("cp-java-refused"))
        .findFirst().orElseThrow(() -> new AssertionError("no refusal in " + seen));
    assertEquals("second.ttl", refusal.span().file(), refusal.format());
  }
}
