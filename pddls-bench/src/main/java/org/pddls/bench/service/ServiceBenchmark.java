package org.pddls.bench.service;

import jakarta.json.Json;
import jakarta.json.JsonObject;
import java.io.IOException;
import java.io.StringReader;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadInfo;
import java.lang.management.ThreadMXBean;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.pddls.server.LoadRun;
import org.pddls.server.PlanningServer;
import org.pddls.server.Scenes;
import org.pddls.server.ServerSettings;

/**
 * The planning service's figures, printed as a table: time from start to the first answer, heap per worker,
 * warm {@code /plan} latency for the paper's example (one client), throughput and p50/p99 under load (32
 * clients), the same through {@code /jobs} with {@code Prefer: wait}, a 2,000-request load mixing the
 * pegs-and-holes example under three contradictory scenes and the stacking example (every answer checked),
 * how long after its limit a request that overruns it is answered, and how soon a worker whose job was
 * deleted answers the next request. The server runs in this JVM on 127.0.0.1 with a port the system picks;
 * the request loop is the bounded load test's ({@link LoadRun}).
 *
 * <p>{@code ServiceBenchmark [--requests 2000] [--clients 32] [--workers CORES] [--root DIR]}
 */
public final class ServiceBenchmark {

  private static final String PAPER_PLAN = "pick-n-insert CylindricalPillar_1 CylindricalHole_4";

  private final HttpClient http = HttpClient.newBuilder().connectTimeout(Duration.ofSeconds(10)).build();
  private URI base;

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
    System.setProperty("pddls.fixtures", root.resolve("src/test/resources").toString());
    new ServiceBenchmark().run(requests, clients, workers);
  }

  private void run(int requests, int clients, int workers) throws Exception {
    long heapBefore = usedHeap();
    long start = System.nanoTime();
    ServerSettings settings = ServerSettings.builder().port(0).workers(workers).maxQueue(4 * clients)
        .knowledge(Scenes.ontology("pegs-and-holes.ttl")).knowledge(Scenes.ontology("pegs-and-holes-objects.ttl"))
        .build();
    try (PlanningServer server = PlanningServer.start(settings)) {
      base = server.uri();
      // The objects are in the server's knowledge: the request carries no scene.
      JsonObject paper = Scenes.pegs(null);
      String first = LoadRun.outcome(post("/plan", paper, null));
      double firstSeconds = (System.nanoTime() - start) / 1e9;
      if (!first.equals(PAPER_PLAN)) {
        throw new IllegalStateException("unexpected first answer: " + first);
      }
      long heapPerWorker = (usedHeap() - heapBefore) / workers;
      System.out.printf(Locale.ROOT, "pddls serve, %d workers, %d cores, JDK %s%n", workers,
          Runtime.getRuntime().availableProcessors(), Runtime.version().feature());
      System.out.printf(Locale.ROOT, "start to first answer: %.2f s (in-process; the CLI adds its JVM start)%n",
          firstSeconds);
      System.out.printf(Locale.ROOT, "heap per worker: %.1f MiB (heap used after warm-up / workers)%n%n",
          heapPerWorker / 1048576.0);
      List<LoadRun.Case> paperOnly = List.of(new LoadRun.Case(paper, PAPER_PLAN));
      LoadRun.run(base, "/plan", paperOnly, 300, 2, null);
      System.out.println("| run | requests | clients | errors | wrong | p50 | p99 | throughput |");
      System.out.println("|---|---|---|---|---|---|---|---|");
      row("warm /plan, the paper's example", LoadRun.run(base, "/plan", paperOnly, 500, 1, null));
      Map<String, Long> before = cpuByThreadKind();
      row("warm /plan, the paper's example", LoadRun.run(base, "/plan", paperOnly, requests, clients, null));
      Map<String, Long> spent = cpuByThreadKind();
      spent.replaceAll((kind, nanos) -> nanos - before.getOrDefault(kind, 0L));
      row("warm /jobs (Prefer: wait=30)", LoadRun.run(base, "/jobs", paperOnly, requests, clients, "wait=30"));
      System.out.println();
      double workerMs = spent.getOrDefault("worker", 0L) / 1e6 / requests;
      double jettyMs = spent.getOrDefault("jetty", 0L) / 1e6 / requests;
      System.out.printf(Locale.ROOT, "CPU per warm /plan (the %d-client run, thread CPU time / requests): worker %.2f ms,"
          + " Jetty %.2f ms, timer %.3f ms; %d cores at that cost: %.0f plans/s%n%n", clients, workerMs, jettyMs,
          spent.getOrDefault("timer", 0L) / 1e6 / requests, Runtime.getRuntime().availableProcessors(),
          Runtime.getRuntime().availableProcessors() * 1000 / (workerMs + jettyMs));
      limits(paper);
    }
    // The scenes come with each request here: the server knows the common sense only.
    ServerSettings common = ServerSettings.builder().port(0).workers(workers).maxQueue(4 * clients)
        .knowledge(Scenes.ontology("pegs-and-holes.ttl")).knowledge(Scenes.ontology("stacking.ttl")).build();
    try (PlanningServer server = PlanningServer.start(common)) {
      row("mixed scenes + stacking, /plan", LoadRun.run(server.uri(), "/plan", Scenes.mixedLoad(), requests, clients,
          null));
    }
    System.exit(0);
  }

  /**
   * A search over its 1 s limit: how long after the limit its answer came; a deleted job's search: how long
   * from the DELETE until the (only free) worker answered the paper's example.
   */
  private void limits(JsonObject paper) throws Exception {
    for (int i = 0; i < 3; i++) {
      long t = System.nanoTime();
      String status = LoadRun.outcome(post("/plan", Scenes.pigeonhole(14, 1), null));
      System.out.printf(Locale.ROOT, "timeout 1 s, a search that would run far longer: %s after %.0f ms%n", status,
          (System.nanoTime() - t) / 1e6);
    }
    for (int i = 0; i < 3; i++) {
      // One job per worker, so that the next request waits for a cancelled one.
      int workers = health().getInt("workers");
      List<String> jobs = new java.util.ArrayList<>();
      for (int w = 0; w < workers; w++) {
        HttpResponse<String> r = send(HttpRequest.newBuilder(base.resolve("/jobs"))
            .header("Content-Type", "application/json")
            .POST(HttpRequest.BodyPublishers.ofString(Scenes.pigeonhole(14, 120).toString())));
        jobs.add(r.headers().firstValue("Location").orElseThrow());
      }
      while (health().getInt("running") < workers) {
        Thread.sleep(10);
      }
      long t = System.nanoTime();
      for (String job : jobs) {
        send(HttpRequest.newBuilder(base.resolve(job)).DELETE());
      }
      String outcome = LoadRun.outcome(post("/plan", paper, null));
      System.out.printf(Locale.ROOT, "%d running searches deleted, then the paper's example: %s after %.1f ms%n",
          workers, outcome.equals(PAPER_PLAN) ? "solved" : outcome, (System.nanoTime() - t) / 1e6);
    }
    System.out.println();
  }

  /**
   * CPU time of this JVM's live threads by kind: the server's workers ({@code pddls-worker-}), Jetty's pool
   * ({@code qtp}), the timer, the rest (the clients). Threads that ended are not counted (the reasoner's
   * short OWL tasks, {@code pddls-owl-}, when a call has one).
   */
  private static Map<String, Long> cpuByThreadKind() {
    ThreadMXBean threads = ManagementFactory.getThreadMXBean();
    Map<String, Long> cpu = new TreeMap<>();
    for (ThreadInfo info : threads.getThreadInfo(threads.getAllThreadIds())) {
      if (info == null) {
        continue;
      }
      long nanos = threads.getThreadCpuTime(info.getThreadId());
      String name = info.getThreadName();
      String kind = name.startsWith("pddls-worker-") ? "worker"
          : name.startsWith("qtp") ? "jetty" : name.equals("pddls-timer") ? "timer" : "other";
      if (nanos > 0) {
        cpu.merge(kind, nanos, Long::sum);
      }
    }
    return cpu;
  }

  private static void row(String name, LoadRun.Result r) {
    System.out.printf(Locale.ROOT, "| %s | %d | %d | %d | %d | %.1f ms | %.1f ms | %.0f/s |%n", name, r.requests(),
        r.clients(), r.errors(), r.wrongCount(), r.percentileMillis(50), r.percentileMillis(99), r.perSecond());
  }

  private JsonObject health() throws IOException, InterruptedException {
    return json(send(HttpRequest.newBuilder(base.resolve("/health")).GET()).body());
  }

  private JsonObject post(String path, JsonObject body, String prefer) throws IOException, InterruptedException {
    HttpRequest.Builder b = HttpRequest.newBuilder(base.resolve(path)).header("Content-Type", "application/json")
        .POST(HttpRequest.BodyPublishers.ofString(body.toString()));
    if (prefer != null) {
      b.header("Prefer", prefer);
    }
    return json(send(b).body());
  }

  private HttpResponse<String> send(HttpRequest.Builder b) throws IOException, InterruptedException {
    return http.send(b.timeout(Duration.ofSeconds(120)).build(), HttpResponse.BodyHandlers.ofString());
  }

  private static JsonObject json(String text) {
    try (var reader = Json.createReader(new StringReader(text))) {
      return reader.readObject();
    }
  }

  private static long usedHeap() {
    System.gc();
    Runtime rt = Runtime.getRuntime();
    return rt.totalMemory() - rt.freeMemory();
  }
}
