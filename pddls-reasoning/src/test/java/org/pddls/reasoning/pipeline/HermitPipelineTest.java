package org.pddls.reasoning.pipeline;

import org.pddls.reasoning.pipeline.internal.Materializers;
import org.pddls.reasoning.pipeline.internal.PipelineResult;
import org.pddls.reasoning.pipeline.internal.ReasoningPipeline;
import org.pddls.reasoning.pipeline.internal.AssertedGraph;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.pddls.reasoning.cp.TestKnowledge.demo2;
import static org.pddls.reasoning.cp.TestKnowledge.iri;

import java.util.List;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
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

  /** Boxes a and b; a rule establishes {@code near} between any two; the ontology says nothing of near. */
  private static KnowledgeBase boxes() {
    return KnowledgeBase.builder().add("boxes.ttl", """
        @prefix : <urn:ex:> . @prefix owl: <http://www.w3.org/2002/07/owl#> .
        :Box a owl:Class . :a a owl:NamedIndividual , :Box . :b a owl:NamedIndividual , :Box .
        :near <uri:pddls#establishedWith>
            "SELECT ?x ?y WHERE { ?x a <urn:ex:Box> . ?y a <urn:ex:Box> . FILTER (?x != ?y) }"@sparql .
        """, null, null).build(ErrorHandler.silent());
  }

  private static PipelineResult runOverBoxes(List<AssertedGraph> sources) {
    KnowledgeBase kb = boxes();
    return ReasoningPipeline.create(Materializers.hermit(OwlReasoner.create().prepare(kb)))
        .run(kb, sources, List.of(PredicateSignature.of("urn:ex:near", 2)), ErrorHandler.silent());
  }

  @Test
  void establishedFactsAreFoundByEveryPatternOfTheResultGraph() {
    PipelineResult r = runOverBoxes(List.of());
    Triple ab = Triple.create(iri("urn:ex:a"), iri("urn:ex:near"), iri("urn:ex:b"));
    Triple ba = Triple.create(iri("urn:ex:b"), iri("urn:ex:near"), iri("urn:ex:a"));
    assertEquals(java.util.Set.of(ab, ba), java.util.Set.copyOf(r.established()));
    Graph g = r.graph();
    assertEquals(List.of(ab), g.find(iri("urn:ex:a"), iri("urn:ex:near"), Node.ANY).toList());
    assertEquals(List.of(ab), g.find(Node.ANY, Node.ANY, iri("urn:ex:b")).filterKeep(t -> t.getPredicate().equals(iri("urn:ex:near"))).toList());
    assertEquals(2, g.find(Node.ANY, iri("urn:ex:near"), Node.ANY).toList().size());
    assertEquals(true, g.contains(ab));
    assertEquals(false, g.contains(Triple.create(iri("urn:ex:a"), iri("urn:ex:near"), iri("urn:ex:a"))));
    assertEquals(true, g.find().toList().containsAll(List.of(ab, ba)));
  }

  @Test
  void factsThatTheProblemsTriplesMakeMeaningfulReachTheSecondOwlStep() {
    // near means nothing to the ontology, but the caller's own triples make it a sub-property of close: the
    // OWL step after the rules must run, and infer close.
    Graph data = Graphs.newGraph();
    data.add(Triple.create(iri("urn:ex:near"), iri("http://www.w3.org/2000/01/rdf-schema#subPropertyOf"),
        iri("urn:ex:close")));
    data.add(Triple.create(iri("urn:ex:close"), RDF.type.asNode(), iri("http://www.w3.org/2002/07/owl#ObjectProperty")));
    data.add(Triple.create(iri("urn:ex:near"), RDF.type.asNode(), iri("http://www.w3.org/2002/07/owl#ObjectProperty")));
    PipelineResult r = runOverBoxes(List.of(new AssertedGraph("problem", data)));
    Triple close = Triple.create(iri("urn:ex:a"), iri("urn:ex:close"), iri("urn:ex:b"));
    assertEquals(new Provenance.Inferred(Materializers.HERMIT, 1), r.provenanceOf(close).orElse(null),
        () -> r.graph().find().toList().toString());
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
