package org.pddls.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import jakarta.json.Json;
import jakarta.json.JsonObject;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** {@code POST /plan} and the informational endpoints, against a real server on 127.0.0.1. */
class PlanEndpointTest {

  static PlanningServer server;
  static Client client;

  @BeforeAll
  static void start() {
    server = PlanningServer.start(ServerSettings.builder().port(0).workers(2).maxBody(1 << 20)
        .knowledge(Scenes.ontology("pegs-and-holes.ttl")).build());
    client = new Client(server.uri());
  }

  @AfterAll
  static void stop() {
    server.close();
  }

  static String firstStep(JsonObject answer) {
    return answer.getJsonObject("plan").getJsonArray("steps").getJsonObject(0).toString();
  }

  @Test
  void solvesThePapersExampleWithTheScenesKnowledge() {
    Client.Reply r = client.post("/plan", Scenes.pegs(Scenes.scene("CylindricalHole", 3.0)));
    assertEquals(200, r.code(), r.body());
    JsonObject a = r.json();
    assertEquals("solved", a.getString("status"));
    assertTrue(firstStep(a).contains("CylindricalPillar_1"), a.toString());
    assertTrue(a.getJsonObject("metrics").containsKey("total_ms"));
    assertTrue(a.getJsonArray("added_facts").toString().contains("insertable"), a.toString());
  }

  @Test
  void everySearchTheManifestListsIsAcceptedAndAnOtherIsNot() {
    JsonObject embedded = client.get("/planners").json().getJsonArray("planners").getJsonObject(0);
    var searches = embedded.getJsonArray("search");
    assertTrue(searches.toString().contains("\"lama\""), embedded.toString());
    for (var search : searches.getValuesAs(jakarta.json.JsonString.class)) {
      JsonObject body = Json.createObjectBuilder(Scenes.pegs(Scenes.scene("CylindricalHole", 3.0)))
          .add("search", search.getString()).build();
      Client.Reply r = client.post("/plan", body);
      assertEquals("solved", r.json().getString("status"), search + ": " + r.body());
    }
    JsonObject other = Json.createObjectBuilder(Scenes.pegs(Scenes.scene("CylindricalHole", 3.0)))
        .add("search", "bfs").build();
    assertEquals(422, client.post("/plan", other).code());
  }

  @Test
  void aHoleTooSmallIsUnsolvable() {
    Client.Reply r = client.post("/plan", Scenes.pegs(Scenes.scene("CylindricalHole", 1.0)));
    assertEquals(200, r.code(), r.body());
    assertEquals("unsolvable", r.json().getString("status"), r.body());
    assertTrue(r.json().containsKey("reason"));
  }

  @Test
  void syntaxErrorsComeBackAsDiagnosticsOfTheirSource() {
    JsonObject body = Json.createObjectBuilder(Scenes.pegs(null))
        .add("problem", "(define (problem p)\n  (:domain example-ur5-domain)\n  (:init (available x)")
        .build();
    Client.Reply r = client.post("/plan", body);
    assertEquals(422, r.code(), r.body());
    JsonObject d = r.json().getJsonArray("diagnostics").getJsonObject(0);
    assertEquals("invalid", r.json().getString("status"));
    assertEquals("problem", d.getString("source"), r.body());
    assertTrue(d.getInt("line") >= 1, r.body());
    assertEquals("error", d.getString("severity"));
  }

  @Test
  void badSceneKnowledgeIsNamedByItsIndex() {
    JsonObject body = Json.createObjectBuilder(Scenes.pegs(null))
        .add("knowledge", Json.createArrayBuilder()
            .add(Json.createObjectBuilder().add("format", "turtle").add("text", Scenes.scene("CylindricalHole", 3)))
            .add(Json.createObjectBuilder().add("format", "turtle").add("text", "<a> <b> .\n")))
        .build();
    Client.Reply r = client.post("/plan", body);
    assertEquals(422, r.code(), r.body());
    assertEquals("knowledge[1]", r.json().getJsonArray("diagnostics").getJsonObject(0).getString("source"), r.body());
  }

  @Test
  void refusesOtherMediaTypesAndLargeBodies() {
    assertEquals(415, client.post("/plan", "text/plain", "(define)").code());
    String big = "{\"problem\": \"" + "x".repeat(2 << 20) + "\"}";
    assertEquals(413, client.post("/plan", "application/json", big).code());
    // A body nested deeper than the JSON limit is 400 with its position, not a stack overflow (500).
    String deep = "{\"problem\": " + "[".repeat(100_000) + "]".repeat(100_000) + "}";
    Client.Reply tooDeep = client.post("/plan", "application/json", deep);
    assertEquals(400, tooDeep.code(), tooDeep.body());
    assertTrue(tooDeep.body().contains("deeper than 1000 levels"), tooDeep.body());
    assertEquals(400, client.post("/plan", "application/json", "{not json").code());
  }

  @Test
  void informationalEndpoints() {
    assertEquals(200, client.get("/health").code());
    assertEquals("ready", client.get("/health").json().getString("status"));
    JsonObject openapi = client.get("/openapi.json").json();
    assertEquals("3.1.0", openapi.getString("openapi"));
    for (String path : new String[] {"/plan", "/jobs", "/jobs/{id}", "/resolve", "/validate", "/planners", "/health",
        "/metrics"}) {
      assertTrue(openapi.getJsonObject("paths").containsKey(path), path);
    }
    JsonObject planners = client.get("/planners").json();
    assertEquals("embedded", planners.getJsonArray("planners").getJsonObject(0).getString("name"));
    assertTrue(client.get("/").body().contains("<"));
    assertEquals(404, client.get("/nothing-here").code());
  }

  @Test
  void resolveGivesThePlainPddlAndTheAddedFacts() {
    JsonObject body = Json.createObjectBuilder()
        .add("domain", Scenes.scenario("pegs-and-holes", "domain.pddls"))
        .add("problem", Scenes.scenario("pegs-and-holes", "problem.pddls"))
        .add("knowledge", Json.createArrayBuilder().add(Json.createObjectBuilder().add("format", "turtle")
            .add("text", Scenes.scene("CylindricalHole", 3.0))))
        .build();
    Client.Reply r = client.post("/resolve", body);
    assertEquals(200, r.code(), r.body());
    assertEquals("resolved", r.json().getString("status"));
    assertTrue(r.json().getString("problem").contains("(insertable CylindricalPillar_1 CylindricalHole_4)"), r.body());
    assertTrue(!r.json().getString("domain").contains(":context"), r.body());
  }

  @Test
  void validateNamesTheFailingStepsLine() {
    String domain = Scenes.pigeonhole(3, 5).getJsonArray("domains").getString(0);
    String problem = Scenes.pigeonhole(3, 5).getString("problem");
    JsonObject good = Json.createObjectBuilder().add("domain", domain).add("problem", problem)
        .add("plan", "(put p0 h0)\n(put p1 h1)\n").build();
    Client.Reply r = client.post("/validate", good);
    assertEquals(422, r.code(), r.body());
    JsonObject d = r.json().getJsonArray("diagnostics").getJsonObject(0);
    assertEquals("plan", d.getString("source"), r.body());
    assertEquals("plan-invalid", d.getString("code"), r.body());
    JsonObject wrongStep = Json.createObjectBuilder(good).add("plan", "(put p0 h0)\n(put p1 h0)\n").build();
    Client.Reply w = client.post("/validate", wrongStep);
    assertEquals(2, w.json().getJsonArray("diagnostics").getJsonObject(0).getInt("line"), w.body());
  }
}
