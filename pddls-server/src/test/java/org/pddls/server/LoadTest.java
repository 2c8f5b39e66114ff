package org.pddls.server;

import static org.junit.jupiter.api.Assertions.assertEquals;

import jakarta.json.Json;
import jakarta.json.JsonObject;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.Test;

/**
 * A bounded load (it stops by itself): 200 {@code /plan} requests from 8 clients mixing the paper's pegs and
 * holes under three contradictory scenes and the stacking example; every answer must be the right one. The
 * full 2,000 requests from 32 clients, with figures, is {@code org.pddls.bench.service.ServiceBenchmark}.
 */
class LoadTest {

  static final int REQUESTS = 200;
  static final int CLIENTS = 8;

  static JsonObject stacking() {
    return Json.createObjectBuilder().add("problem", Scenes.scenario("stacking", "problem.pddls"))
        .add("domains", Json.createArrayBuilder().add(Scenes.scenario("stacking", "domain.pddls")))
        .add("format", "json").build();
  }

  static String outcome(JsonObject answer) {
    if (!answer.getString("status").equals("solved")) {
      return answer.getString("status");
    }
    var steps = answer.getJsonObject("plan").getJsonArray("steps");
    StringBuilder sb = new StringBuilder();
    for (int i = 0; i < steps.size(); i++) {
      JsonObject s = steps.getJsonObject(i);
      sb.append(i == 0 ? "" : " ").append(s.getString("action"));
      s.getJsonArray("arguments").forEach(a -> sb.append(' ').append(a.asJsonObject().getString("name")));
    }
    return sb.toString();
  }

  @Test
  void everyAnswerUnderLoadIsTheRightOne() throws Exception {
    try (PlanningServer server = PlanningServer.start(ServerSettings.builder().port(0).workers(2).maxQueue(256)
        .knowledge(Scenes.ontology("pegs-and-holes.ttl")).knowledge(Scenes.ontology("stacking.ttl")).build())) {
      Client client = new Client(server.uri());
      List<JsonObject> bodies = List.of(ConcurrencyTest.request(0), ConcurrencyTest.request(1),
          ConcurrencyTest.request(2), stacking());
      // The right answers, from one request each on a quiet server.
      List<String> expected = new ArrayList<>();
      for (JsonObject b : bodies) {
        Client.Reply r = client.post("/plan", b);
        assertEquals(200, r.code(), r.body());
        expected.add(outcome(r.json()));
      }
      assertEquals("pick-n-insert CylindricalPillar_1 CylindricalHole_4", expected.get(0));
      assertEquals("pick-n-insert TriangularPillar_2 CylindricalHole_4", expected.get(1));
      assertEquals("unsolvable", expected.get(2));
      ExecutorService clients = Executors.newFixedThreadPool(CLIENTS);
      try {
        List<Future<String>> answers = new ArrayList<>();
        for (int i = 0; i < REQUESTS; i++) {
          int kind = i % bodies.size();
          answers.add(clients.submit(() -> {
            Client.Reply r = client.post("/plan", bodies.get(kind));
            return r.code() == 200 ? outcome(r.json()) : "HTTP " + r.code() + " " + r.body();
          }));
        }
        Map<String, Integer> wrong = new TreeMap<>();
        for (int i = 0; i < REQUESTS; i++) {
          String got = answers.get(i).get();
          if (!got.equals(expected.get(i % bodies.size()))) {
            wrong.merge(i % bodies.size() + ": " + got, 1, Integer::sum);
          }
        }
        assertEquals(Map.of(), wrong);
      } finally {
        clients.shutdownNow();
      }
    }
  }
}
