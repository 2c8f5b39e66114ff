package org.pddls.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import jakarta.json.JsonObject;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** Workers, isolation between requests, limits and the queue, against a real server on 127.0.0.1. */
class ConcurrencyTest {

  static PlanningServer server;
  static Client client;

  @BeforeAll
  static void start() {
    server = PlanningServer.start(ServerSettings.builder().port(0).workers(2)
        .knowledge(Scenes.ontology("pegs-and-holes.ttl")).build());
    client = new Client(server.uri());
  }

  @AfterAll
  static void stop() {
    server.close();
  }

  /** What each scene must give: the pillar that goes into the hole, or unsolvable. */
  static String expected(int scene) {
    return switch (scene) {
      case 0 -> "CylindricalPillar_1";
      case 1 -> "TriangularPillar_2";
      default -> "unsolvable";
    };
  }

  static JsonObject request(int scene) {
    return Scenes.pegs(switch (scene) {
      case 0 -> Scenes.scene("CylindricalHole", 3.0);
      case 1 -> Scenes.scene("TriangularHole", 3.0);
      default -> Scenes.scene("CylindricalHole", 1.0);
    });
  }

  static String outcome(JsonObject answer) {
    if (!answer.getString("status").equals("solved")) {
      return answer.getString("status");
    }
    JsonObject step = answer.getJsonObject("plan").getJsonArray("steps").getJsonObject(0);
    return step.getJsonArray("arguments").getJsonObject(0).getString("name");
  }

  @Test
  void concurrentRequestsWithContradictoryScenesEachGetTheirOwnAnswer() throws Exception {
    ExecutorService clients = Executors.newFixedThreadPool(6);
    try {
      List<Future<String>> answers = new ArrayList<>();
      for (int i = 0; i < 30; i++) {
        int scene = i % 3;
        answers.add(clients.submit(() -> {
          Client.Reply r = client.post("/plan", request(scene));
          return r.code() == 200 ? scene + ":" + outcome(r.json()) : scene + ":HTTP " + r.code() + " " + r.body();
        }));
      }
      for (int i = 0; i < answers.size(); i++) {
        assertEquals(i % 3 + ":" + expected(i % 3), answers.get(i).get());
      }
    } finally {
      clients.shutdownNow();
    }
  }

  @Test
  void aRequestOverItsLimitAnswersTimeLimit() {
    long start = System.nanoTime();
    Client.Reply r = client.post("/plan", Scenes.pigeonhole(14, 1));
    double seconds = (System.nanoTime() - start) / 1e9;
    assertEquals(200, r.code(), r.body());
    assertEquals("time-limit", r.json().getString("status"), r.body());
    // Loose on purpose (a shared machine): the search alone would run the default 30 s.
    assertTrue(seconds < 10, "answered after " + seconds + " s");
  }

  @Test
  void jobsAnswerAtOnceWhenDoneWithinTheirWait() {
    Client.Reply r = client.post("/jobs", request(0), "Prefer", "wait=30");
    assertEquals(200, r.code(), r.body());
    assertEquals("CylindricalPillar_1", outcome(r.json()));
    String location = r.response().headers().firstValue("Location").orElseThrow();
    Client.Reply again = client.get(location);
    assertEquals(200, again.code());
    assertEquals("solved", again.json().getString("status"));
  }

  @Test
  void aJobCanBeFollowedAndCancelled() throws Exception {
    Client.Reply r = client.post("/jobs", Scenes.pigeonhole(14, 3));
    assertEquals(202, r.code(), r.body());
    String location = r.response().headers().firstValue("Location").orElseThrow();
    assertTrue(location.startsWith("/jobs/"), location);
    String status = client.get(location).json().getString("status");
    assertTrue(status.equals("queued") || status.equals("running"), status);
    Client.Reply cancelled = client.delete(location);
    assertEquals(200, cancelled.code(), cancelled.body());
    assertEquals(404, client.get("/jobs/no-such-job").code());
    String after = client.get(location).json().getString("status");
    assertTrue(after.equals("cancelled") || after.equals("running"), after);
  }

  @Test
  void metricsCountRequestsByEndpointAndStatus() {
    client.get("/health");
    String metrics = client.get("/metrics").body();
    assertTrue(metrics.contains("pddls_requests_total{endpoint=\"/health\",status=\"200\"}"), metrics);
    assertTrue(metrics.contains("# TYPE pddls_request_seconds histogram"), metrics);
    assertTrue(metrics.contains("pddls_jobs_queued"), metrics);
  }
}
