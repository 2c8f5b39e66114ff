package org.pddls.reasoning.owl.structural;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.stream.LongStream;
import java.util.stream.Stream;
import org.apache.jena.graph.Graph;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.kb.internal.Graphs;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFParser;

/**
 * Random knowledge inside the fragment gives HermiT's answers on the structural path; knowledge just outside
 * it (and extra facts outside it) goes to HermiT and gives HermiT's answers, or its error.
 */
class GeneratedEquivalenceTest {

  private static final String PREFIXES = """
      @prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .
      @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
      @prefix owl: <http://www.w3.org/2002/07/owl#> .
      @prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
      @prefix ex: <http://e.org/> .
      ex:A rdfs:subClassOf ex:B . ex:B rdfs:subClassOf ex:C . ex:a a ex:A . ex:b a ex:C .
      ex:A ex:shape ex:Circle . ex:a ex:size 2.0 .
      """;

  @TestFactory
  Stream<DynamicTest> randomKnowledgeInsideTheFragment() {
    return LongStream.range(0, 40).mapToObj(seed -> DynamicTest.dynamicTest("seed " + seed, () -> {
      String ttl = RandomFragmentKnowledge.of(seed);
      KnowledgeBase kb = kb(ttl);
      BothPaths.Compared c = BothPaths.compare("seed " + seed + ":\n" + ttl, kb, ProblemLikeFacts.of(kb.graph()));
      assertTrue(c.structural(), () -> "inside the fragment, answered structurally:\n" + ttl);
    }));
  }

  static Stream<String> justOutside() {
    return Stream.of(
        "ex:A owl:disjointWith ex:C .",
        "ex:C owl:disjointWith ex:Circle . ex:a a ex:Circle .",
        "ex:A rdfs:subClassOf [ a owl:Restriction ; owl:onProperty ex:rel ; owl:someValuesFrom ex:B ] .",
        "ex:val a owl:DatatypeProperty . ex:a ex:val \"abc\"^^xsd:integer .",
        "ex:val a owl:DatatypeProperty . ex:a ex:val \"2020-01-01\"^^xsd:date .",
        "ex:a ex:size \"x\"^^ex:myType .",
        "ex:rel a owl:ObjectProperty . ex:inv owl:inverseOf ex:rel . ex:a ex:rel ex:b .",
        "ex:rel a owl:ObjectProperty ; rdfs:subPropertyOf ex:up . ex:a ex:rel ex:b .",
        "ex:rel a owl:ObjectProperty ; rdfs:domain ex:D . ex:a ex:rel ex:b .",
        "ex:a owl:sameAs ex:b .",
        "ex:A owl:equivalentClass ex:D .",
        "ex:A rdfs:subClassOf owl:Nothing .",
        "owl:Thing rdfs:subClassOf ex:A .",
        "ex:p a owl:ObjectProperty, owl:DatatypeProperty .",
        "ex:A a owl:ObjectProperty .",
        "ex:rel a owl:ObjectProperty, owl:TransitiveProperty . ex:a ex:rel ex:b . ex:b ex:rel ex:a .",
        "[] a ex:A .",
        "ex:p a rdf:Property . ex:a ex:p ex:b .");
  }

  @ParameterizedTest
  @MethodSource("justOutside")
  void knowledgeJustOutsideTheFragmentGoesToHermit(String extraTtl) {
    KnowledgeBase kb = kb(PREFIXES + extraTtl);
    BothPaths.Compared c = BothPaths.compare(extraTtl, kb, ProblemLikeFacts.of(kb.graph()));
    assertFalse(c.structural(), "outside the fragment: " + extraTtl);
  }

  /**
   * HermiT refuses the malformed value while loading; in OWL the literal denotes nothing, so on both paths
   * the knowledge has no model: bad input with its own code, not an internal error.
   */
  @org.junit.jupiter.api.Test
  void anIllTypedDataValueIsInconsistentKnowledgeOnBothPaths() {
    KnowledgeBase kb = kb(PREFIXES + "ex:val a owl:DatatypeProperty . ex:a ex:val \"abc\"^^xsd:integer .");
    for (org.pddls.reasoning.owl.ReasonerSettings s : java.util.List.of(
        org.pddls.reasoning.owl.ReasonerSettings.DEFAULT, BothPaths.HERMIT)) {
      org.pddls.reasoning.owl.InconsistentKnowledgeException e = org.junit.jupiter.api.Assertions.assertThrows(
          org.pddls.reasoning.owl.InconsistentKnowledgeException.class,
          () -> org.pddls.reasoning.owl.OwlReasoner.create(s).prepare(kb));
      assertTrue(e.diagnostics().get(0).code().equals("ill-typed-literal")
          && e.getMessage().contains("\"abc\""), e::getMessage);
    }
  }

  @org.junit.jupiter.api.Test
  void extraFactsOutsideTheFragmentPrepareHermitOnThatCall() {
    org.pddls.reasoning.owl.OwlInferences owl = org.pddls.reasoning.owl.OwlReasoner.create().prepare(kb(PREFIXES));
    assertFalse(owl.timings().containsKey("load"), "HermiT not prepared yet: " + owl.timings());
    Graph extra = Graphs.newGraph();
    extra.add(org.apache.jena.graph.Triple.create(org.apache.jena.graph.NodeFactory.createURI("http://e.org/a"),
        org.apache.jena.vocabulary.OWL2.sameAs.asNode(), org.apache.jena.graph.NodeFactory.createURI("http://e.org/b")));
    Graph inferred = owl.infer(extra, java.util.List.of("http://e.org/a", "http://e.org/b"));
    assertTrue(inferred.contains(org.apache.jena.graph.NodeFactory.createURI("http://e.org/b"),
        org.apache.jena.vocabulary.RDF.type.asNode(), org.apache.jena.graph.NodeFactory.createURI("http://e.org/A")),
        "b is the same as a, an A: " + BothPaths.text(inferred));
    assertTrue(owl.timings().containsKey("structural") && owl.timings().containsKey("load"), owl.timings()::toString);
  }

  static Stream<String> extraOutside() {
    return Stream.of(
        "ex:a owl:sameAs ex:b .",
        "ex:a a [ a owl:Restriction ; owl:onProperty ex:rel ; owl:someValuesFrom ex:B ] .",
        "ex:A owl:disjointWith ex:C . ",
        "ex:new a owl:ObjectProperty . ex:a ex:new ex:b .",
        "ex:a ex:size \"abc\"^^xsd:integer .");
  }

  @ParameterizedTest
  @MethodSource("extraOutside")
  void extraFactsOutsideTheFragmentAreAnsweredByHermit(String extraTtl) {
    KnowledgeBase kb = kb(PREFIXES);
    Graph extra = Graphs.newGraph();
    RDFParser.fromString(PREFIXES.lines().filter(l -> l.startsWith("@prefix")).reduce("", (a, b) -> a + b + "\n")
        + extraTtl, Lang.TURTLE).parse(extra);
    BothPaths.Compared c = BothPaths.compare("extra " + extraTtl, kb, extra);
    assertTrue(c.structural(), "the knowledge itself is inside");
  }

  private static KnowledgeBase kb(String ttl) {
    return KnowledgeBase.builder().add("generated.ttl", ttl, KnowledgeFormat.TURTLE, null).build(ErrorHandler.silent());
  }
}
