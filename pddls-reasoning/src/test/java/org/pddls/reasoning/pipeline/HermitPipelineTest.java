package org.pddls.reasoning.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.pddls.reasoning.cp.TestKnowledge.demo2;
import static org.pddls.reasoning.cp.TestKnowledge.iri;

import java.util.List;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.RDF;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.cp.PredicateSignature;
import org.pddls.reasoning.cp.TestKnowledge;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.internal.Graphs;
import org.pddls.reasoning.owl.Entailment;
import org.pddls.reasoning.owl.OwlInferences;
import org.pddls.reasoning.owl.OwlReasoner;

/** OWL (HermiT) → CP → OWL (HermiT) over a knowledge base, with file provenance and entailment checks. */
class HermitPipelineTest {

  private static final Triple INSERTABLE = Triple.create(
      demo2("CylindricalPillar_1"), iri(TestKnowledge.INSERTABLE), demo2("CylindricalHole_4"));

  private static KnowledgeBase pegsAndHoles() {
    return KnowledgeBase.builder()
        .add(TestKnowledge.example("pegs-and-holes.ttl"))
        .add(TestKnowledge.example("pegs-and-holes-objects.ttl"))
        .build(ErrorHandler.silent());
  }

  @Test
  void hermitBeforeAndAfterTheRulesWithFileProvenance() {
    KnowledgeBase kb = pegsAndHoles();
    OwlInferences owl = OwlReasoner.create().prepare(kb);
    PipelineResult r = ReasoningPipeline.create(Materializers.hermit(owl))
        .run(kb, List.of(), List.of(PredicateSignature.of(TestKnowledge.INSERTABLE, 2)), ErrorHandler.silent());
    assertEquals(List.of(INSERTABLE), r.established());
    Provenance after = new Provenance.Inferred(Materializers.HERMIT, 1);
    assertEquals(after, r.provenanceOf(Triple.create(demo2("CylindricalHole_4"),
        iri(TestKnowledge.SHAPES + "accepts"), demo2("CylindricalPillar_1"))).orElse(null), "inverse");
    Triple asserted = Triple.create(demo2("CylindricalHole_4"), RDF.type.asNode(),
        iri(TestKnowledge.SHAPES + "CylindricalHole"));
    assertEquals(new Provenance.Asserted(List.of(kb.sourcesOf(asserted).get(0).name())),
        r.provenanceOf(asserted).orElseThrow());
  }

  @Test
  void entailmentIsThreeValued() {
    KnowledgeBase kb = KnowledgeBase.builder().add("disjoint.ttl", """
        @prefix : <urn:ex:> . @prefix owl: <http://www.w3.org/2002/07/owl#> .
        :Cat a owl:Class ; owl:disjointWith :Dog . :Dog a owl:Class .
        :likes a owl:ObjectProperty .
        :tom a owl:NamedIndividual , :Cat . :rex a owl:NamedIndividual .
        [] a owl:NegativePropertyAssertion ; owl:sourceIndividual :tom ;
           owl:assertionProperty :likes ; owl:targetIndividual :rex .
        """, null, null).build(ErrorHandler.silent());
    OwlInferences owl = OwlReasoner.create().prepare(kb);
    Graph none = Graphs.newGraph();
    Triple tomCat = Triple.create(iri("urn:ex:tom"), RDF.type.asNode(), iri("urn:ex:Cat"));
    Triple tomDog = Triple.create(iri("urn:ex:tom"), RDF.type.asNode(), iri("urn:ex:Dog"));
    Triple rexDog = Triple.create(iri("urn:ex:rex"), RDF.type.asNode(), iri("urn:ex:Dog"));
    Triple likes = Triple.create(iri("urn:ex:tom"), iri("urn:ex:likes"), iri("urn:ex:rex"));
    Triple likedBack = Triple.create(iri("urn:ex:rex"), iri("urn:ex:likes"), iri("urn:ex:tom"));
    assertEquals(Entailment.ENTAILED, owl.entailment(none, tomCat));
    assertEquals(Entailment.CONTRADICTED, owl.entailment(none, tomDog));
    assertEquals(Entailment.NOT_ENTAILED, owl.entailment(none, rexDog));
    assertEquals(Entailment.CONTRADICTED, owl.entailment(none, likes));
    assertEquals(Entailment.NOT_ENTAILED, owl.entailment(none, likedBack));
    Graph extra = Graphs.newGraph();
    extra.add(rexDog);
    assertEquals(Entailment.ENTAILED, owl.entailment(extra, rexDog), "with the extra facts");
    assertEquals(Entailment.NOT_ENTAILED, owl.entailment(none, rexDog), "extra facts do not stay");
  }
}
