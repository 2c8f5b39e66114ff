package org.pddls.reasoning.cp;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.pddls.reasoning.cp.TestKnowledge.demo2;

import java.util.List;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphUtil;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.pipeline.internal.Materializers;

/** The example knowledge of ontologies/examples: each rule variant establishes exactly the paper's fact. */
class PegsAndHolesRulesTest {

  private static final List<List<org.apache.jena.graph.Node>> CANDIDATES = List.of(
      List.of(demo2("CylindricalPillar_1"), demo2("TriangularPillar_2")), List.of(demo2("CylindricalHole_4")));

  @ParameterizedTest(name = "{0} rule in {1}")
  @CsvSource({
    "SPARQL, pegs-and-holes.ttl",
    "SHACL_SHAPE, pegs-and-holes-shacl-rule.ttl",
    "SHACL_SHAPE, pegs-and-holes-pair-shape.ttl"
  })
  void establishesInsertableCylindricalPillar1IntoCylindricalHole4(RuleForm form, String ruleFile) {
    Graph data = TestKnowledge.load(TestKnowledge.example("pegs-and-holes.ttl"),
        TestKnowledge.example("pegs-and-holes-objects.ttl"), TestKnowledge.example(ruleFile));
    // The rules need OWL inferences (each object's section shape comes from an owl:hasValue restriction).
    Graph inferred = Materializers.jenaOwlMicro().infer(data);
    GraphUtil.addInto(data, inferred);
    ConditionalPredicates cp = ConditionalPredicates.create();
    List<ConditionalRule> rules =
        cp.discover(data, ErrorHandler.silent()).stream().filter(r -> r.form() == form).toList();
    assertEquals(1, rules.size(), rules::toString);
    CpResult result = cp.evaluate(data, rules,
        List.of(PredicateSignature.withCandidates(TestKnowledge.INSERTABLE, CANDIDATES)), ErrorHandler.silent());
    assertEquals(List.of(List.of(demo2("CylindricalPillar_1"), demo2("CylindricalHole_4"))),
        result.facts().stream().map(EstablishedFact::arguments).toList());
    assertEquals(rules.get(0), result.facts().get(0).rule());
    assertEquals(List.of(), result.warnings());
  }
}
