package org.pddls.server;

import jakarta.json.Json;
import jakarta.json.JsonObject;
import java.io.IOException;
import java.io.StringReader;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/**
 * A bounded load against a running server: {@code requests} bodies sent by {@code clients} concurrent
 * clients, round-robin over the cases, every answer checked against its case's expected outcome, every
 * latency kept. The request loop of the bounded load test ({@code LoadTest}, which asserts on the result)
 * and of {@code pddls-bench}'s {@code ServiceBenchmark} (which prints it).
 */
public final class LoadRun {

  /** A request body and the outcome it must get ({@link #outcome}); null: the first answer's, sent alone. */
  public record Case(JsonObject body, String expected) {}

  /**
   * What a run measured: non-200 answers or failed exchanges ({@code errors}), wrong answers by case and
   * outcome, and the latencies in nanoseconds, sorted.
   */
  public record Result(int requests, int clients, int errors, Map<String, Integer> wrong, long[] sortedNanos,
      double seconds) {

    public int wrongCount() {
      return wrong.values().stream().mapToInt(Integer::intValue).sum();
    }

    /** The nearest-rank percentile, in milliseconds. */
    public double percentileMillis(double p) {
      int rank = (int) Math.ceil(p / 100.0 * sortedNanos.length);
      return sortedNanos[Math.max(0, Math.min(sortedNanos.length - 1, rank - 1))] / 1e6;
    }

    public double perSecond() {
      return requests / seconds;
    }
  }

  private LoadRun() {}

  /** The outcome of a {@code /plan} answer: its steps, "action arg arg", or its status when not solved. */
  public static String outcome(JsonObject answer) {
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

  /**
   * Runs the load on {@code path} ({@code /plan} or {@code /jobs}, with {@code prefer} as its
   * {@code Prefer} header, or null) and waits for every answer.
   */
  public static Result run(URI base, String path, List<Case> cases, int requests, int clients, String prefer)
      throws IOException, InterruptedException {
    ExecutorService io = Executors.newFixedThreadPool(8);
    ExecutorService pool = Executors.newFixedThreadPool(clients);
    try {
      HttpClient http = HttpClient.newBuilder().connectTimeout(Duration.ofSeconds(10)).executor(io).build();
      List<String> expected = new ArrayList<>();
      for (Case c : cases) {
        expected.add(c.expected() != null ? c.expected() : outcome(send(http, base, "/plan", c.body(), null)));
      }
      long[] latencies = new long[requests];
      List<Future<String>> answers = new ArrayList<>();
      long start = System.nanoTime();
      for (int i = 0; i < requests; i++) {
        int index = i;
        answers.add(pool.submit(() -> {
          long t = System.nanoTime();
          JsonObject answer = send(http, base, path, cases.get(index % cases.size()).body(), prefer);
          latencies[index] = System.nanoTime() - t;
          return outcome(answer);
        }));
      }
      int errors = 0;
      Map<String, Integer> wrong = new TreeMap<>();
      for (int i = 0; i < requests; i++) {
        int kind = i % cases.size();
        try {
          String got = answers.get(i).get();
          if (!got.equals(expected.get(kind))) {
            wrong.merge("case " + kind + ": " + got, 1, Integer::sum);
          }
        } catch (ExecutionException e) {
          errors++;
        }
      }
      double seconds = (System.nanoTime() - start) / 1e9;
      long[] sorted = latencies.clone();
      Arrays.sort(sorted);
      return new Result(requests, clients, errors, wrong, sorted, seconds);
    } finally {
      pool.shutdownNow();
      io.shutdownNow();
    }
  }

  private static JsonObject send(HttpClient http, URI base, String path, JsonObject body, String prefer)
      throws IOException, InterruptedException {
    HttpRequest.Builder b = HttpRequest.newBuilder(base.resolve(path)).header("Content-Type", "application/json")
        .timeout(Duration.ofSeconds(120)).POST(HttpRequest.BodyPublishers.ofString(body.toString()));
    if (prefer != null) {
      b.header("Prefer", prefer);
    }
    HttpResponse<String> r = http.send(b.build(), HttpResponse.BodyHandlers.ofString());
    if (r.statusCode() != 200) {
      throw new IOException("HTTP " + r.statusCode() + ": " + r.body());
    }
    try (var reader = Json.createReader(new StringReader(r.body()))) {
      return reader.readObject();
    }
  }
}
