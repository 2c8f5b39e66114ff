package org.pddls.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import jakarta.json.Json;
import jakarta.json.JsonObject;
import java.io.IOException;
import java.io.OutputStream;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Cancelling frees the worker: a deleted job's search, a search whose client left, and an external planner's
 * process tree. One worker, so that a quick request answered within its own short limit proves the
 * long one (limit two minutes) let go of it.
 */
class CancellationTest {

  /** The long requests' limit: nothing but a cancellation ends them while the test runs. */
  private static final double LONG = 120;
  /** Against hangs only (a shared machine): a worker still held by a long request would not answer in it. */
  private static final int QUICK_LIMIT = 20;
  /** How long a poll waits for what it looks for: against hangs only, it returns as soon as it sees it. */
  private static final long PATIENCE_NANOS = TimeUnit.SECONDS.toNanos(60);

  static PlanningServer server;
  static Client client;

  @BeforeAll
  static void start() {
    server = PlanningServer.start(ServerSettings.builder().port(0).workers(1)
        .knowledge(Scenes.ontology("pegs-and-holes.ttl")).build());
    client = new Client(server.uri());
  }

  @AfterAll
  static void stop() {
    server.close();
  }

  /** The paper's example with a short limit, answered only if the one worker is free. */
  private static void workerAnswersAQuickRequest() {
    JsonObject quick = Json.createObjectBuilder(ConcurrencyTest.request(0)).add("timeout", QUICK_LIMIT).build();
    Client.Reply r = client.post("/plan", quick);
    assertEquals(200, r.code(), r.body());
    assertEquals("CylindricalPillar_1", ConcurrencyTest.outcome(r.json()), r.body());
  }

  private static String awaitJob(String location, String status) throws InterruptedException {
    String now = "";
    for (long end = System.nanoTime() + PATIENCE_NANOS; !now.equals(status) && System.nanoTime() - end < 0; ) {
      now = client.get(location).json().getString("status");
      if (!now.equals(status)) {
        Thread.sleep(25);
      }
    }
    return now;
  }

  private static void awaitRunning(int running) throws InterruptedException {
    for (long end = System.nanoTime() + PATIENCE_NANOS;
        client.get("/health").json().getInt("running") != running && System.nanoTime() - end < 0; ) {
      Thread.sleep(25);
    }
    assertEquals(running, client.get("/health").json().getInt("running"));
  }

  @Test
  void aDeletedJobsSearchStopsAndTheWorkerTakesTheNextRequest() throws Exception {
    Client.Reply r = client.post("/jobs", Scenes.pigeonhole(14, LONG));
    assertEquals(202, r.code(), r.body());
    String location = r.response().headers().firstValue("Location").orElseThrow();
    assertEquals("running", awaitJob(location, "running"));
    assertEquals(200, client.delete(location).code());
    workerAnswersAQuickRequest();
    assertEquals("cancelled", awaitJob(location, "cancelled"));
  }

  @Test
  void aClientThatLeavesMidRequestFreesItsWorker() throws Exception {
    byte[] body = Scenes.pigeonhole(14, LONG).toString().getBytes(StandardCharsets.UTF_8);
    try (Socket socket = new Socket(server.uri().getHost(), server.port())) {
      OutputStream out = socket.getOutputStream();
      out.write(("POST /plan HTTP/1.1\r\nHost: " + server.uri().getAuthority() + "\r\nContent-Type: application/json"
          + "\r\nContent-Length: " + body.length + "\r\n\r\n").getBytes(StandardCharsets.US_ASCII));
      out.write(body);
      out.flush();
      awaitRunning(1);
    }
    workerAnswersAQuickRequest();
    awaitRunning(0);
  }

  @Test
  void aDeletedJobsExternalPlannerProcessTreeIsGone(@TempDir Path dir) throws Exception {
    Path pids = dir.resolve("pids");
    SleepingScriptPlanner.pids = pids;
    JsonObject job = Json.createObjectBuilder(Scenes.pigeonhole(3, LONG))
        .add("planner", SleepingScriptPlanner.NAME).build();
    Client.Reply r = client.post("/jobs", job);
    assertEquals(202, r.code(), r.body());
    String location = r.response().headers().firstValue("Location").orElseThrow();
    for (long end = System.nanoTime() + PATIENCE_NANOS; !Files.exists(pids) && System.nanoTime() - end < 0; ) {
      Thread.sleep(25);
    }
    List<Long> processes = new ArrayList<>();
    for (String pid : Files.readString(pids).trim().split("\\s+")) {
      processes.add(Long.parseLong(pid));
    }
    assertEquals(2, processes.size(), processes.toString());
    assertTrue(processes.stream().allMatch(CancellationTest::running), "the script and its sleep run");
    assertEquals(200, client.delete(location).code());
    assertEquals("cancelled", awaitJob(location, "cancelled"));
    for (long pid : processes) {
      assertFalse(running(pid), "process " + pid + " still runs");
    }
    workerAnswersAQuickRequest();
  }

  @Test
  void aJobOverItsLimitEndsWithTheTimeLimit() throws Exception {
    Client.Reply r = client.post("/jobs", Scenes.pigeonhole(14, 1));
    assertEquals(202, r.code(), r.body());
    String location = r.response().headers().firstValue("Location").orElseThrow();
    assertEquals("time-limit", awaitJob(location, "time-limit"));
  }

  /** Alive and not a zombie: a killed child whose parent died too may wait for init as a zombie. */
  private static boolean running(long pid) {
    if (ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false)) {
      try {
        String stat = Files.readString(Path.of("/proc", Long.toString(pid), "stat"));
        char state = stat.charAt(stat.lastIndexOf(')') + 2);
        return state != 'Z' && state != 'X';
      } catch (IOException | RuntimeException e) {
        return ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false);
      }
    }
    return false;
  }
}
