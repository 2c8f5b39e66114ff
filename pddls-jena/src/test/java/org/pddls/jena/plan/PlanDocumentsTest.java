package org.pddls.jena.plan;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.StringReader;
import java.io.StringWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import org.apache.jena.query.QueryExecutionFactory;
import org.apache.jena.query.ResultSet;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.ModelFactory;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanStep;
import org.pddls.jena.context.ContextResolver;
import org.pddls.jena.context.LinkedNames;

class PlanDocumentsTest {

  private static final Path SCENARIO =
      Path.of(System.getProperty("pddls.fixtures", "../src/test/resources"), "scenarios", "pegs-and-holes");

  private static LinkedPlan paperPlan() {
    PddlParser parser = PddlParser.create();
    DiagnosticCollector diags = new DiagnosticCollector(null);
    Domain domain = parser.parseDomain(SCENARIO.resolve("domain.pddls"), diags);
    Problem problem = parser.parseProblem(SCENARIO.resolve("problem.pddls"), diags);
    LinkedNames names = ContextResolver.create().resolve(problem, domain, diags);
    Plan plan = Plan.of(List.of(PlanStep.of("pick-n-insert", "CylindricalPillar_1", "CylindricalHole_4"),
        PlanStep.of("pick-n-insert", "TriangularPillar_2", "unbound-hole")));
    return LinkedPlan.of(plan, List.of(names));
  }

  @Test
  void stepsCarryTheirSkillAndObjectIris() {
    LinkedStep first = paperPlan().steps().get(0);
    assertEquals(Optional.of("uri:cril/action/pick-n-insert"), first.actionIri());
    assertEquals(List.of(Optional.of("uri:cril/demo2/CylindricalPillar_1"),
        Optional.of("uri:cril/demo2/CylindricalHole_4")), first.argumentIris());
    assertEquals(Optional.empty(), paperPlan().steps().get(1).argumentIris().get(1));
  }

  @Test
  void jsonLdReadsAsAnOrderedListOfSkillsOnObjects() {
    StringWriter out = new StringWriter();
    PlanDocuments.writeJsonLd(paperPlan(), new PlanDocuments.Header("d", "p", "embedded"), out);
    Model model = ModelFactory.createDefaultModel();
    model.read(new StringReader(out.toString()), null, "JSON-LD");
    String query = """
        PREFIX pddls: <uri:pddls#>
        PREFIX rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#>
        SELECT ?action ?first WHERE {
          ?plan a pddls:Plan ; pddls:planner "embedded" ; pddls:step/rdf:first ?step .
          ?step pddls:action ?action ; pddls:stepIndex 1 ; pddls:argument/rdf:first/pddls:objectIri ?first .
        }""";
    try (var exec = QueryExecutionFactory.create(query, model)) {
      ResultSet rows = exec.execSelect();
      assertTrue(rows.hasNext(), out::toString);
      var row = rows.next();
      assertEquals("uri:cril/action/pick-n-insert", row.getResource("action").getURI());
      assertEquals("uri:cril/demo2/CylindricalPillar_1", row.getResource("first").getURI());
      assertFalse(rows.hasNext());
    }
  }

  @Test
  void jsonIsTheSameDocumentWithoutContext() {
    StringWriter json = new StringWriter();
    PlanDocuments.writeJson(paperPlan(), new PlanDocuments.Header("d", "p", "embedded"), json);
    String text = json.toString();
    assertFalse(text.contains("@context"));
    assertTrue(text.contains("\"actionIri\": \"uri:cril/action/pick-n-insert\""), text);
    assertTrue(text.contains("\"name\": \"unbound-hole\""), text);
    assertTrue(text.contains("\"cost\": 2"), text);
  }
}
