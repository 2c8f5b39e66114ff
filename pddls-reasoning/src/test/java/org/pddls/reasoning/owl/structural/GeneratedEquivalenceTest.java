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

  private static final String PREFIXES = BothPaths.TURTLE_PREFIXES + """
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

  /**
   * Random knowledge with the fragment's axioms together: the same answers on both paths, and most of it
   * (the knowledge bases that are consistent, equate nothing and keep OWL 2 DL's restrictions) answered
   * structurally. Knowledge that goes to HermiT whole is not compared: both paths are HermiT then, and where
   * individuals are equated HermiT's own {@code owl:sameAs} answers vary from one reasoner to the next.
   */
  @org.junit.jupiter.api.Test
  void randomKnowledgeWithAxiomsGivesHermitsAnswers() {
    int structural = 0;
    int seeds = 50;
    for (long seed = 0; seed < seeds; seed++) {
      String ttl = RandomHornKnowledge.of(seed);
      KnowledgeBase kb = kb(ttl);
      if (!structurally(kb)) {
        continue;
      }
      assertTrue(BothPaths.compare("axioms, seed " + seed + ":\n" + ttl, kb, ProblemLikeFacts.of(kb.graph()))
          .structural());
      structural++;
    }
    assertTrue(structural >= seeds / 3, "answered structurally: " + structural + " of " + seeds);
  }

  private static boolean structurally(KnowledgeBase kb) {
    try {
      return org.pddls.reasoning.owl.OwlReasoner.create().prepare(kb)
          instanceof org.pddls.reasoning.owl.internal.structural.StructuralInferences;
    } catch (RuntimeException inconsistentOrOtherwiseRefused) {
      return false;
    }
  }

  static Stream<String> insideWithAxioms() {
    return Stream.of(
        "ex:rel a owl:ObjectProperty ; rdfs:domain ex:D ; rdfs:range ex:E . ex:a ex:rel ex:b .",
        "ex:A owl:equivalentClass ex:D . ex:D rdfs:subClassOf ex:E .",
        "ex:rel a owl:ObjectProperty, owl:TransitiveProperty . ex:a ex:rel ex:b . ex:b ex:rel ex:a .",
        "ex:rel a owl:ObjectProperty, owl:SymmetricProperty . ex:a ex:rel ex:b .",
        "ex:rel a owl:ObjectProperty . ex:inv a owl:ObjectProperty ; owl:inverseOf ex:rel . ex:a ex:rel ex:b .",
        "ex:rel a owl:ObjectProperty ; rdfs:subPropertyOf ex:up . ex:up a owl:ObjectProperty . ex:a ex:rel ex:b .",
        "ex:rel a owl:ObjectProperty ; owl:equivalentProperty ex:eq . ex:eq a owl:ObjectProperty . ex:a ex:eq ex:b .",
        "ex:shape a owl:ObjectProperty , owl:FunctionalProperty . "
            + "ex:A rdfs:subClassOf [ a owl:Restriction ; owl:onProperty ex:shape ; owl:hasValue ex:Circle ] .",
        "ex:shape a owl:ObjectProperty . ex:Round a owl:Class ; "
            + "owl:equivalentClass [ a owl:Restriction ; owl:onProperty ex:shape ; owl:hasValue ex:Circle ] . "
            + "ex:b ex:shape ex:Circle .",
        "ex:is a owl:ObjectProperty . ex:B owl:equivalentClass [ a owl:Restriction ; owl:onProperty ex:is ; "
            + "owl:hasSelf true ] . ex:on a owl:ObjectProperty ; owl:propertyChainAxiom ( ex:is owl:topObjectProperty ex:is ) .",
        "ex:p a owl:ObjectProperty . ex:q a owl:ObjectProperty . ex:pq a owl:ObjectProperty ; "
            + "owl:propertyChainAxiom ( ex:p ex:q ) . ex:a ex:p ex:b . ex:b ex:q ex:a .",
        "ex:A owl:disjointWith ex:D . ex:d a ex:D .",
        "ex:val a owl:DatatypeProperty , owl:FunctionalProperty ; rdfs:range xsd:decimal ; rdfs:domain ex:D .");
  }

  @ParameterizedTest
  @MethodSource("insideWithAxioms")
  void knowledgeWithTheFragmentsAxiomsIsAnsweredStructurally(String extraTtl) {
    assertTrue(comparedStructurally(extraTtl), "inside the fragment: " + extraTtl);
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
        "ex:a owl:sameAs ex:b .",
        "ex:A rdfs:subClassOf owl:Nothing .",
        "owl:Thing rdfs:subClassOf ex:A .",
        "ex:p a owl:ObjectProperty, owl:DatatypeProperty .",
        "ex:A a owl:ObjectProperty .",
        "ex:f a owl:ObjectProperty, owl:FunctionalProperty . ex:a ex:f ex:b . ex:a ex:f ex:c .",
        "ex:f a owl:ObjectProperty, owl:FunctionalProperty, owl:TransitiveProperty . ex:a ex:f ex:b .",
        "ex:val a owl:DatatypeProperty ; rdfs:range xsd:integer . ex:a ex:val 2.0 .",
        "ex:val a owl:DatatypeProperty ; rdfs:range xsd:dateTime .",
        "ex:val a owl:DatatypeProperty . ex:A rdfs:subClassOf [ a owl:Restriction ; owl:onProperty ex:val ; "
            + "owl:hasValue 2 ] .",
        "ex:rel a owl:ObjectProperty . ex:A rdfs:subClassOf _:r . ex:D rdfs:subClassOf _:r . "
            + "_:r a owl:Restriction ; owl:onProperty ex:rel ; owl:hasValue ex:b .",
        "ex:rel a owl:ObjectProperty ; owl:propertyChainAxiom ( ex:rel ex:rel ) .",
        "ex:p a owl:ObjectProperty . ex:rel a owl:ObjectProperty ; owl:propertyChainAxiom ( owl:topObjectProperty ex:p ) .",
        "ex:p a owl:ObjectProperty . ex:rel a owl:ObjectProperty ; owl:propertyChainAxiom ( ex:p ex:p ) . "
            + "ex:A rdfs:subClassOf [ a owl:Restriction ; owl:onProperty ex:rel ; owl:hasSelf true ] .",
        "ex:rel a owl:ObjectProperty ; rdfs:range ex:R . ex:R owl:disjointWith ex:A . ex:b ex:rel ex:a .",
        "[] a ex:A .",
        "ex:p a rdf:Property . ex:a ex:p ex:b .");
  }

  @ParameterizedTest
  @MethodSource("justOutside")
  void knowledgeJustOutsideTheFragmentGoesToHermit(String extraTtl) {
    assertFalse(comparedStructurally(extraTtl), "outside the fragment: " + extraTtl);
  }

  /** The base knowledge plus {@code extraTtl} through both paths: whether the structural one answered. */
  private static boolean comparedStructurally(String extraTtl) {
    KnowledgeBase kb = kb(PREFIXES + extraTtl);
    return BothPaths.compare(extraTtl, kb, ProblemLikeFacts.of(kb.graph())).structural();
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
    RDFParser.fromString(BothPaths.TURTLE_PREFIXES + extraTtl, Lang.TURTLE).parse(extra);
    BothPaths.Compared c = BothPaths.compare("extra " + extraTtl, kb, extra);
    assertTrue(c.structural(), "the knowledge itself is inside");
  }

  private static KnowledgeBase kb(String ttl) {
    return KnowledgeBase.builder().add("generated.ttl", ttl, KnowledgeFormat.TURTLE, null).build(ErrorHandler.silent());
  }
}
