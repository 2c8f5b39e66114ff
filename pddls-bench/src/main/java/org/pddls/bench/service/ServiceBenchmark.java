package org.pddls.bench.service;

import jakarta.json.Json;
import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import java.io.IOException;
import java.io.StringReader;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.pddls.server.PlanningServer;
import org.pddls.server.ServerSettings;

/**
 * The planning service's figures, printed as a table: time from start to the first answer, heap per worker,
 * warm {@code /plan} latency for the paper's example (one client), throughput and p50/p99 under load (32
 * clients), the same through {@code /jobs} with {@code Prefer: wait}, and a 2,000-request load mixing the
 * pegs-and-holes example under three contradictory scenes and the stacking example, checking every answer.
 * The server runs in this JVM on 127.0.0.1 with a port the system picks.
 *
 * <p>{@code ServiceBenchmark [--requests 2000] [--clients 32] [--workers CORES] [--root DIR]}
 */
public final class ServiceBenchmark {

  private final HttpClient http = HttpClient.newBuilder().connectTimeout(Duration.ofSeconds(10))
      .executor(Executors.newFixedThreadPool(8)).build();
  private final Path root;
  private URI base;

  private ServiceBenchmark(Path root) {
    this.root = root;
  }

  public static void main(String[] args) throws Exception {
    int requests = 2000;
    int clients = 32;
    int workers = Runtime.getRuntime().availableProcessors();
    Path root = Path.of(System.getProperty("pddls.root", "."));
    for (int i = 0; i < args.length; i++) {
      switch (args[i]) {
        case "--requests" -> requests = Integer.parseInt(args[++i]);
        case "--clients" -> clients = Integer.parseInt(args[++i]);
        case "--workers" -> workers = Integer.parseInt(args[++i]);
        case "--root" -> root = Path.of(args[++i]);
        default -> throw new IllegalArgumentException("unknown option " + args[i]);
      }
    }
    new ServiceBenchmark(root).run(requests, clients, workers);
  }

  private void run(int requests, int clients, int workers) throws Exception {
    Path examples = root.resolve("ontologies/examples");
    long heapBefore = usedHeap();
    long start = System.nanoTime();
    ServerSettings settings = ServerSettings.builder().port(0).workers(workers).maxQueue(4 * clients)
        .knowledge(examples.resolve("pegs-and-holes.ttl")).knowledge(examples.resolve("pegs-and-holes-objects.ttl"))
        .build();
    try (PlanningServer server = PlanningServer.start(settings)) {
      base = server.uri();
      JsonObject paper = pegs(null);
      String first = post("/plan", paper, null);
      double firstSeconds = (System.nanoTime() - start) / 1e9;
      check(first, "pick-n-insert CylindricalPillar_1 CylindricalHole_4");
      long heapPerWorker = (usedHeap() - heapBefore) / workers;
      System.out.printf(Locale.ROOT, "pddls serve, %d workers, %d cores, JDK %s%n", workers,
          Runtime.getRuntime().availableProcessors(), Runtime.version().feature());
      System.out.printf(Locale.ROOT, "start to first answer: %.2f s (in-process; the CLI adds its JVM start)%n",
          firstSeconds);
      System.out.printf(Locale.ROOT, "heap per worker: %.1f MiB (heap used after warm-up / workers)%n%n",
          heapPerWorker / 1048576.0);
      for (int i = 0; i < 200; i++) {
        post("/plan", paper, null);
      }
      System.out.println("| run | requests | clients | errors | wrong | p50 | p99 | throughput |");
      System.out.println("|---|---|---|---|---|---|---|---|");
      List<Case> paperOnly = List.of(new Case(paper, "pick-n-insert CylindricalPillar_1 CylindricalHole_4"));
      load("warm /plan, the paper's example", "/plan", paperOnly, 500, 1, null);
      load("warm /plan, the paper's example", "/plan", paperOnly, requests, clients, null);
      load("warm /jobs (Prefer: wait=30)", "/jobs", paperOnly, requests, clients, "wait=30");
    }
    // The scenes come with each request here: the server knows the common sense only.
    ServerSettings common = ServerSettings.builder().port(0).workers(workers).maxQueue(4 * clients)
        .knowledge(examples.resolve("pegs-and-holes.ttl")).knowledge(examples.resolve("stacking.ttl")).build();
    try (PlanningServer server = PlanningServer.start(common)) {
      base = server.uri();
      List<Case> mixed = List.of(
          new Case(pegs(scene("CylindricalHole", 3.0)), "pick-n-insert CylindricalPillar_1 CylindricalHole_4"),
          new Case(pegs(scene("TriangularHole", 3.0)), "pick-n-insert TriangularPillar_2 CylindricalHole_4"),
          new Case(pegs(scene("CylindricalHole", 1.0)), "unsolvable"),
          new Case(stacking(), null));
      load("mixed scenes + stacking, /plan", "/plan", mixed, requests, clients, null);
    }
    System.exit(0);
  }

  private record Case(JsonObject body, String expected) {}

  private void load(String name, String path, List<Case> cases, int requests, int clients, String prefer)
      throws Exception {
    // Stacking's plan is taken from its first answer on a quiet server.
    List<String> expected = new ArrayList<>();
    for (Case c : cases) {
      expected.add(c.expected() != null ? c.expected() : outcome(post("/plan", c.body(), null)));
    }
    ExecutorService pool = Executors.newFixedThreadPool(clients);
    long[] latencies = new long[requests];
    List<Future<Boolean>> results = new ArrayList<>();
    long start = System.nanoTime();
    for (int i = 0; i < requests; i++) {
      int index = i;
      results.add(pool.submit(() -> {
        long t = System.nanoTime();
        String answer = post(path, cases.get(index % cases.size()).body(), prefer);
        latencies[index] = System.nanoTime() - t;
        return answer != null && outcome(answer).equals(expected.get(index % cases.size()));
      }));
    }
    int errors = 0;
    int wrong = 0;
    for (Future<Boolean> f : results) {
      try {
        if (!f.get()) {
          wrong++;
        }
      } catch (java.util.concurrent.ExecutionException e) {
        errors++;
      }
    }
    double seconds = (System.nanoTime() - start) / 1e9;
    pool.shutdownNow();
    long[] sorted = latencies.clone();
    Arrays.sort(sorted);
    System.out.printf(Locale.ROOT, "| %s | %d | %d | %d | %d | %.1f ms | %.1f ms | %.0f/s |%n", name, requests,
        clients, errors, wrong, sorted[requests / 2] / 1e6, sorted[(int) Math.min(requests - 1, requests * 0.99)] / 1e6,
        requests / seconds);
  }

  private String post(String path, JsonObject body, String prefer) throws IOException, InterruptedException {
    HttpRequest.Builder b = HttpRequest.newBuilder(base.resolve(path)).header("Content-Type", "application/json")
        .timeout(Duration.ofSeconds(120)).POST(HttpRequest.BodyPublishers.ofString(body.toString()));
    if (prefer != null) {
      b.header("Prefer", prefer);
    }
    HttpResponse<String> r = http.send(b.build(), HttpResponse.BodyHandlers.ofString());
    if (r.statusCode() != 200) {
      throw new IOException("HTTP " + r.statusCode() + ": " + r.body());
    }
    return r.body();
  }

  private static String outcome(String answerText) {
    JsonObject answer;
    try (var reader = Json.createReader(new StringReader(answerText))) {
      answer = reader.readObject();
    }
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

  private static void check(String answer, String expected) {
    if (!outcome(answer).equals(expected)) {
      throw new IllegalStateException("unexpected answer: " + answer);
    }
  }

  private JsonObject pegs(String scene) throws IOException {
    JsonArrayBuilder knowledge = Json.createArrayBuilder();
    if (scene != null) {
      knowledge.add(Json.createObjectBuilder().add("format", "turtle").add("text", scene));
    }
    return Json.createObjectBuilder().add("problem", scenario("pegs-and-holes", "problem.pddls"))
        .add("domains", Json.createArrayBuilder().add(scenario("pegs-and-holes", "domain.pddls")))
        .add("knowledge", knowledge).add("format", "json").build();
  }

  private JsonObject stacking() throws IOException {
    return Json.createObjectBuilder().add("problem", scenario("stacking", "problem.pddls"))
        .add("domains", Json.createArrayBuilder().add(scenario("stacking", "domain.pddls"))).add("format", "json")
        .build();
  }

  /** The scene's hole; the pillars are those of the example's objects file. */
  private static String scene(String holeKind, double holeSize) {
    return "@prefix shapes: <uri:cril/shapes#> .\n"
        + "<uri:cril/demo2/CylindricalPillar_1> a shapes:CylindricalPillar ; shapes:size 2.0 .\n"
        + "<uri:cril/demo2/TriangularPillar_2> a shapes:TriangularPillar ; shapes:size 2.0 .\n"
        + "<uri:cril/demo2/CylindricalHole_4> a shapes:" + holeKind + " ; shapes:size " + holeSize + " .\n";
  }

  private String scenario(String name, String file) throws IOException {
    return Files.readString(root.resolve("src/test/resources/scenarios").resolve(name).resolve(file));
  }

  private static long usedHeap() {
    System.gc();
    Runtime rt = Runtime.getRuntime();
    return rt.totalMemory() - rt.freeMemory();
  }
}
