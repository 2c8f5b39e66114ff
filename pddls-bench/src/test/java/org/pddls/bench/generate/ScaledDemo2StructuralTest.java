package org.pddls.bench.generate;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.StringWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.riot.RDFDataMgr;
import org.apache.jena.riot.RDFFormat;
import org.apache.jena.vocabulary.RDF;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.owl.OwlInferences;
import org.pddls.reasoning.owl.OwlReasoner;
import org.pddls.reasoning.owl.ReasonerSettings;

/**
 * The scaled demo2 (IBM's T-box, N pillars and holes, each rule variant) gives HermiT's answers on the default
 * path, and the SPARQL variant, IBM's, is answered structurally (without HermiT).
 */
class ScaledDemo2StructuralTest {

  @ParameterizedTest
  @EnumSource(PegsAndHolesGenerator.Rule.class)
  void bothPathsAgree(PegsAndHolesGenerator.Rule rule) {
    PegsAndHolesGenerator g = new PegsAndHolesGenerator(12, 42);
    StringWriter ttl = new StringWriter();
    RDFDataMgr.write(ttl, g.knowledge(rule), RDFFormat.TURTLE);
    KnowledgeBase kb = KnowledgeBase.builder().add("scaled.ttl", ttl.toString(), KnowledgeFormat.TURTLE, null)
        .build(ErrorHandler.silent());
    OwlInferences structural = OwlReasoner.create().prepare(kb);
    OwlInferences hermit = OwlReasoner.create(ReasonerSettings.builder().structural(false).build()).prepare(kb);
    if (rule == PegsAndHolesGenerator.Rule.SPARQL) {
      assertTrue(structural.timings().containsKey("structural"), structural.timings().toString());
    }
    assertEquals(text(hermit.inferred()), text(structural.inferred()));
    assertEquals(text(hermit.materialize(kb.graph())), text(structural.materialize(kb.graph())));
    List<Node> individuals = new ArrayList<>(g.pillars());
    individuals.addAll(g.holes());
    List<Node> classes = new ArrayList<>();
    for (String c : List.of("Pillar", "Hole", "CylindricalPillar", "SquareHole", "TriangularHole")) {
      classes.add(NodeFactory.createURI(PegsAndHolesGenerator.SHAPES + c));
    }
    Node insertable = NodeFactory.createURI(PegsAndHolesGenerator.INSERTABLE);
    Node size = NodeFactory.createURI(PegsAndHolesGenerator.SHAPES + "size");
    for (Node a : individuals.subList(0, 8)) {
      for (Node c : classes) {
        Triple q = Triple.create(a, RDF.type.asNode(), c);
        assertEquals(hermit.entailment(null, q), structural.entailment(null, q), q.toString());
      }
      for (Node b : individuals.subList(0, 8)) {
        for (Node p : List.of(insertable, size)) {
          Triple q = Triple.create(a, p, b);
          assertEquals(hermit.entailment(null, q), structural.entailment(null, q), q.toString());
        }
      }
    }
  }

  private static String text(Graph g) {
    Set<String> lines = new TreeSet<>();
    g.find().forEachRemaining(t -> lines.add(t.toString()));
    return String.join("\n", lines);
  }
}
