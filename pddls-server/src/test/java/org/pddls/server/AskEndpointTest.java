package org.pddls.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import jakarta.json.Json;
import jakarta.json.JsonArray;
import jakarta.json.JsonObject;
import java.util.List;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * {@code POST /ask}: {@code pddls ask}'s answers and reasons as JSON, over the server's warm knowledge and a
 * request's own; bad literals as 422 diagnostics named by their place in the body.
 */
class AskEndpointTest {

  private static final String ANIMALS = """
      @prefix : <urn:ex:> . @prefix owl: <http://www.w3.org/2002/07/owl#> .
      :Cat a owl:Class ; owl:disjointWith :Dog . :Dog a owl:Class .
      :tom a owl:NamedIndividual , :Cat . :rex a owl:NamedIndividual .
      """;

  private static final String ANIMALS_DOMAIN = """
      (define (domain animals) (:requirements :strips :semantics)
        (:context ex - urn:ex: cat - ex:Cat dog - ex:Dog tom - ex:tom rex - ex:rex)
        (:constants tom rex)
        (:predicates (cat ?x) (dog ?x)))
      """;

  static PlanningServer server;
  static Client client;

  @BeforeAll
  static void start() {
    server = PlanningServer.start(ServerSettings.builder().port(0).workers(1)
        .knowledge(Scenes.ontology("stacking.ttl")).build());
    client = new Client(server.uri());
  }

  @AfterAll
  static void stop() {
    server.close();
  }

  private static JsonObject stacking(String... literals) {
    return Json.createObjectBuilder().add("domain", Scenes.scenario("stacking", "domain.pddls"))
        .add("problem", Scenes.scenario("stacking", "problem.pddls"))
        .add("literals", Json.createArrayBuilder(List.of(literals))).build();
  }

  @Test
  void answersAsTheCommandDoesWithTheReasons() {
    Client.Reply r = client.post("/ask", stacking("(cannot-be-on-top-of book pyramid)",
        "(cannot-be-on-top-of book box)", "(on-table book)", "(not (cannot-be-on-top-of book pyramid))"));
    assertEquals(200, r.code(), r.body());
    assertEquals("answered", r.json().getString("status"), r.body());
    JsonArray answers = r.json().getJsonArray("answers");
    assertEquals(4, answers.size(), r.body());
    assertEquals("entailed (cannot-be-on-top-of book pyramid): inferred by OWL (HermiT)",
        answers.getJsonObject(0).getString("line"));
    assertEquals("entailed", answers.getJsonObject(0).getString("answer"));
    assertEquals("(cannot-be-on-top-of book pyramid)", answers.getJsonObject(0).getString("literal"));
    assertEquals("not-entailed", answers.getJsonObject(1).getString("answer"), r.body());
    assertEquals("entailed (on-table book): asserted in problem", answers.getJsonObject(2).getString("line"));
    assertEquals("contradicted", answers.getJsonObject(3).getString("answer"), r.body());
    assertEquals("the atom: inferred by OWL (HermiT)", answers.getJsonObject(3).getString("reason"));
  }

  @Test
  void aRequestsKnowledgeCountsForThatRequestOnly() {
    JsonObject withScene = Json.createObjectBuilder().add("domain", ANIMALS_DOMAIN)
        .add("literals", Json.createArrayBuilder().add("(cat tom)").add("(dog tom)").add("(dog rex)"))
        .add("knowledge", Json.createArrayBuilder().add(Json.createObjectBuilder().add("format", "turtle")
            .add("text", ANIMALS))).build();
    Client.Reply r = client.post("/ask", withScene);
    assertEquals(200, r.code(), r.body());
    JsonArray answers = r.json().getJsonArray("answers");
    assertEquals("entailed (cat tom): asserted in knowledge[0]", answers.getJsonObject(0).getString("line"));
    assertEquals("contradicted", answers.getJsonObject(1).getString("answer"), r.body());
    assertEquals("not-entailed", answers.getJsonObject(2).getString("answer"), r.body());

    JsonObject without = Json.createObjectBuilder(withScene).remove("knowledge").build();
    Client.Reply again = client.post("/ask", without);
    assertEquals(200, again.code(), again.body());
    assertEquals("not-entailed", again.json().getJsonArray("answers").getJsonObject(0).getString("answer"),
        again.body());
  }

  @Test
  void badLiteralsAre422WithTheCommandsCodesAtTheirPlace() {
    Client.Reply r = client.post("/ask", stacking("(on-table book)", "(cannot-be-on-top-of book table)",
        "(cannot-be-on-top-of ?x box)", "(cannot-be-on-top-of book box"));
    assertEquals(422, r.code(), r.body());
    assertEquals("invalid", r.json().getString("status"));
    String diagnostics = r.json().getJsonArray("diagnostics").toString();
    assertTrue(diagnostics.contains("\"source\":\"literals[1]\"") && diagnostics.contains("unknown-name"),
        diagnostics);
    assertTrue(diagnostics.contains("\"source\":\"literals[2]\"") && diagnostics.contains("not-ground"),
        diagnostics);
    assertTrue(diagnostics.contains("\"source\":\"literals[3]\""), diagnostics);
    assertTrue(!diagnostics.contains("literals[0]"), diagnostics);
  }

  @Test
  void aProblemWithoutItsDomainOrNoLiteralsAreRefused() {
    JsonObject noDomain = Json.createObjectBuilder(stacking("(on-table book)")).remove("domain").build();
    Client.Reply r = client.post("/ask", noDomain);
    assertEquals(422, r.code(), r.body());
    assertTrue(r.body().contains("domain-not-given"), r.body());
    Client.Reply none = client.post("/ask", Json.createObjectBuilder(stacking()).build());
    assertEquals(400, none.code(), none.body());
    assertTrue(none.body().contains("literals"), none.body());
  }
}
