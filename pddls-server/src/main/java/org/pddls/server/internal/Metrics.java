package org.pddls.server.internal;

import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicLongArray;
import java.util.function.IntSupplier;

/** The figures {@code GET /metrics} gives, in the Prometheus text format. Thread-safe. */
public final class Metrics {

  private static final double[] BUCKETS = {0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10, 30};

  private final Map<String, AtomicLong> requests = new ConcurrentHashMap<>();
  private final Map<String, Histogram> latency = new ConcurrentHashMap<>();
  private final AtomicLong plansFound = new AtomicLong();
  private final AtomicLong reasoningNanos = new AtomicLong();
  private final AtomicLong planningNanos = new AtomicLong();

  private static final class Histogram {
    final AtomicLongArray counts = new AtomicLongArray(BUCKETS.length);
    final AtomicLong count = new AtomicLong();
    final AtomicLong sumNanos = new AtomicLong();
  }

  void request(String endpoint, int status, long nanos) {
    requests.computeIfAbsent(endpoint + "\u0000" + status, k -> new AtomicLong()).incrementAndGet();
    Histogram h = latency.computeIfAbsent(endpoint, k -> new Histogram());
    double seconds = nanos / 1e9;
    for (int i = 0; i < BUCKETS.length; i++) {
      if (seconds <= BUCKETS[i]) {
        h.counts.incrementAndGet(i);
      }
    }
    h.count.incrementAndGet();
    h.sumNanos.addAndGet(nanos);
  }

  void planFound() {
    plansFound.incrementAndGet();
  }

  void reasoning(long nanos) {
    reasoningNanos.addAndGet(nanos);
  }

  void planning(long nanos) {
    planningNanos.addAndGet(nanos);
  }

  String text(IntSupplier queued, IntSupplier running) {
    StringBuilder sb = new StringBuilder();
    sb.append("# HELP pddls_requests_total HTTP requests by endpoint and status code.\n");
    sb.append("# TYPE pddls_requests_total counter\n");
    new TreeMap<>(requests).forEach((k, v) -> {
      String[] parts = k.split("\u0000");
      sb.append("pddls_requests_total{endpoint=\"").append(parts[0]).append("\",status=\"").append(parts[1])
          .append("\"} ").append(v.get()).append('\n');
    });
    sb.append("# HELP pddls_request_seconds Request latency by endpoint.\n");
    sb.append("# TYPE pddls_request_seconds histogram\n");
    new TreeMap<>(latency).forEach((endpoint, h) -> {
      for (int i = 0; i < BUCKETS.length; i++) {
        sb.append("pddls_request_seconds_bucket{endpoint=\"").append(endpoint).append("\",le=\"")
            .append(number(BUCKETS[i])).append("\"} ").append(h.counts.get(i)).append('\n');
      }
      sb.append("pddls_request_seconds_bucket{endpoint=\"").append(endpoint).append("\",le=\"+Inf\"} ")
          .append(h.count.get()).append('\n');
      sb.append("pddls_request_seconds_sum{endpoint=\"").append(endpoint).append("\"} ")
          .append(number(h.sumNanos.get() / 1e9)).append('\n');
      sb.append("pddls_request_seconds_count{endpoint=\"").append(endpoint).append("\"} ")
          .append(h.count.get()).append('\n');
    });
    gauge(sb, "pddls_jobs_queued", "Requests and jobs waiting for a worker.", queued.getAsInt());
    gauge(sb, "pddls_jobs_running", "Requests and jobs a worker is running.", running.getAsInt());
    counter(sb, "pddls_plans_found_total", "Plans found.", Long.toString(plansFound.get()));
    counter(sb, "pddls_reasoning_seconds_total", "Time spent resolving.", number(reasoningNanos.get() / 1e9));
    counter(sb, "pddls_planning_seconds_total", "Time spent planning.", number(planningNanos.get() / 1e9));
    return sb.toString();
  }

  private static void gauge(StringBuilder sb, String name, String help, long value) {
    sb.append("# HELP ").append(name).append(' ').append(help).append('\n');
    sb.append("# TYPE ").append(name).append(" gauge\n").append(name).append(' ').append(value).append('\n');
  }

  private static void counter(StringBuilder sb, String name, String help, String value) {
    sb.append("# HELP ").append(name).append(' ').append(help).append('\n');
    sb.append("# TYPE ").append(name).append(" counter\n").append(name).append(' ').append(value).append('\n');
  }

  private static String number(double d) {
    return String.format(Locale.ROOT, "%s", d);
  }
}
