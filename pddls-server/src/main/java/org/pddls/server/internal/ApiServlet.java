package org.pddls.server.internal;

import jakarta.json.JsonObject;
import jakarta.servlet.AsyncContext;
import jakarta.servlet.AsyncEvent;
import jakarta.servlet.AsyncListener;
import jakarta.servlet.http.HttpServlet;
import jakarta.servlet.http.HttpServletRequest;
import jakarta.servlet.http.HttpServletResponse;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.pddls.server.ServerSettings;
import org.pddls.server.SkillSource;

/**
 * Every PDDLS endpoint, by path. Planning requests go to the worker pool; the request thread is released
 * (async) while a worker runs, a timer answers {@code time-limit} shortly after the request's limit, and a
 * client that leaves (its connection closed, {@link Disconnects}, or a failure the container reports on the
 * suspended request) cancels its task.
 */
public final class ApiServlet extends HttpServlet {

  private static final long serialVersionUID = 1L;
  private static final Pattern WAIT = Pattern.compile("(?:^|[;,\\s])wait\\s*=\\s*(\\d+)");
  /** How long after its limit a request is answered time-limit if its worker has not answered yet. */
  private static final Duration ANSWER_SLACK = Duration.ofMillis(500);
  /** How often the connections of waiting and running requests are looked at for clients that left. */
  private static final long DISCONNECT_SWEEP_MILLIS = 100;

  private final transient ServerSettings settings;
  private final transient WorkerPool pool;
  private final transient PlanService plans;
  private final transient Jobs jobs;
  private final transient Metrics metrics;
  private final transient ScheduledExecutorService timer;
  private final transient Operations operations;
  private final transient Disconnects disconnects = new Disconnects();
  private final transient RepositoryEndpoints repository;
  private volatile boolean draining;

  public ApiServlet(ServerSettings settings, Optional<SkillSource> skills, WorkerPool pool, Metrics metrics,
      ScheduledExecutorService timer) {
    this.settings = settings;
    this.pool = pool;
    this.metrics = metrics;
    this.timer = timer;
    this.plans = new PlanService(skills, metrics, settings.workers());
    this.jobs = new Jobs(settings.jobExpiry());
    this.operations = new Operations();
    timer.scheduleWithFixedDelay(disconnects::sweep, DISCONNECT_SWEEP_MILLIS, DISCONNECT_SWEEP_MILLIS,
        TimeUnit.MILLISECONDS);
    this.repository = new RepositoryEndpoints(skills.flatMap(SkillSource::repository), settings.token().isPresent(),
        pool, settings.defaultTimeout());
  }

  /** New requests get 503 from now on (shutdown). */
  public void drain() {
    draining = true;
  }

  @Override
  protected void service(HttpServletRequest req, HttpServletResponse resp) throws IOException {
    long start = System.nanoTime();
    String path = req.getRequestURI().substring(req.getContextPath().length());
    String method = req.getMethod().toUpperCase(Locale.ROOT);
    String endpoint = endpoint(path);
    cors(req, resp);
    if (method.equals("OPTIONS")) {
      resp.setStatus(settings.cors().isPresent() ? 204 : 405);
      return;
    }
    if (!method.equals("GET") && !method.equals("HEAD") && !Http.authorized(req, settings.token())) {
      resp.setHeader("WWW-Authenticate", "Bearer");
      Http.discard(req, settings.maxBody());
      finish(resp, endpoint, start, Answer.error(401, "unauthorized", "unauthorized", "unauthorized"));
      return;
    }
    if (draining && !method.equals("GET")) {
      resp.setHeader("Retry-After", "5");
      finish(resp, endpoint, start, Answer.error(503, "unavailable", "shutting-down", "the server is shutting down"));
      return;
    }
    switch (method + " " + endpoint) {
      case "GET /" -> resource(resp, "index.html", "text/html", endpoint, start);
      case "GET /openapi.json" -> resource(resp, "openapi.json", "application/json", endpoint, start);
      case "GET /health" -> finish(resp, endpoint, start, new Answer(draining ? 503 : 200, Jsons.object()
          .add("status", draining ? "stopping" : "ready").add("workers", pool.workers())
          .add("queued", pool.queued()).add("running", pool.running()).build()));
      case "GET /planners" -> finish(resp, endpoint, start, new Answer(200, PlannerManifest.json(
          plans.plannerMemory(), settings.maxTimeout().toSeconds(), settings.defaultTimeout().toSeconds())));
      case "GET /metrics" -> {
        Http.write(resp, 200, "text/plain; version=0.0.4", metrics.text(pool::queued, pool::running));
        metrics.request(endpoint, 200, System.nanoTime() - start);
      }
      case "POST /plan" -> plan(req, resp, endpoint, start, false);
      case "POST /jobs" -> plan(req, resp, endpoint, start, true);
      case "GET /jobs/{id}" -> job(resp, path.substring("/jobs/".length()), endpoint, start);
      case "DELETE /jobs/{id}" -> cancel(resp, path.substring("/jobs/".length()), endpoint, start);
      case "POST /resolve", "POST /validate", "POST /ask" -> operation(req, resp, endpoint, start);
      case "GET /skills" -> finish(resp, endpoint, start, repository.list(req));
      case "GET /skills/{iri}" -> finish(resp, endpoint, start, repository.skill(path.substring("/skills/".length())));
      case "POST /domains" -> finish(resp, endpoint, start, repository.add(req, settings.maxBody()));
      case "DELETE /domains/{name}" ->
          finish(resp, endpoint, start, repository.remove(path.substring("/domains/".length())));
      default -> finish(resp, endpoint, start, Answer.error(endpoint.equals("other") ? 404 : 405, "invalid",
          endpoint.equals("other") ? "not-found" : "method-not-allowed", method + " " + path + " is not served"));
    }
  }

  private void plan(HttpServletRequest req, HttpServletResponse resp, String endpoint, long start, boolean job)
      throws IOException {
    Object read = Http.readJson(req, settings.maxBody());
    if (read instanceof Answer refused) {
      finish(resp, endpoint, start, refused);
      return;
    }
    PlanRequest request;
    try {
      request = PlanRequest.read((JsonObject) read, settings.defaultTimeout(), settings.maxTimeout());
    } catch (PlanRequest.BadRequest e) {
      finish(resp, endpoint, start, e.answer());
      return;
    }
    Task task = new Task(request.timeout(), (warm, call) -> plans.plan(request, warm, call));
    submit(req, resp, endpoint, start, task, job ? waitSeconds(req) : -1);
  }

  /** {@code /resolve}, {@code /validate}, {@code /ask}: the CLI's commands on a worker. */
  private void operation(HttpServletRequest req, HttpServletResponse resp, String endpoint, long start)
      throws IOException {
    Object read = Http.readJson(req, settings.maxBody());
    if (read instanceof Answer refused) {
      finish(resp, endpoint, start, refused);
      return;
    }
    JsonObject body = (JsonObject) read;
    Task task = new Task(settings.defaultTimeout(), (warm, call) -> operations.run(endpoint, body, warm, call));
    submit(req, resp, endpoint, start, task, -1);
  }

  /**
   * Queues the task (503 when the queue is full) and answers when it is done; for a job ({@code wait >= 0}),
   * 202 with its location unless it is done within {@code wait} seconds.
   */
  private void submit(HttpServletRequest req, HttpServletResponse resp, String endpoint, long start, Task task,
      long wait) throws IOException {
    String id = wait >= 0 ? jobs.add(task) : null;
    if (!pool.offer(task)) {
      if (id != null) {
        jobs.remove(id);
      }
      resp.setHeader("Retry-After", "1");
      finish(resp, endpoint, start, Answer.error(503, "unavailable", "queue-full",
          "every worker is busy and the queue is full; retry later"));
      return;
    }
    // The request's own limit: a worker that has not answered by then is told to stop, and the client is
    // answered time-limit now; a job keeps running only as long as its limit too.
    Duration limit = task.call().limit().plus(ANSWER_SLACK);
    ScheduledFuture<?> limitTimer = timer.schedule(() -> {
      if (!task.answer().isDone()) {
        task.call().cancel();
        pool.withdraw(task);
        task.finish(PlanService.timeLimit("the limit of " + task.call().limit().toMillis() / 1000.0
            + " s passed", 0, 0, 0));
      }
    }, limit.toMillis(), TimeUnit.MILLISECONDS);
    task.answer().thenRun(() -> limitTimer.cancel(false));
    AsyncContext async = req.startAsync();
    long waitMillis = wait < 0 ? limit.toMillis() + 1000 : wait * 1000;
    async.setTimeout(0);
    async.addListener(new AsyncListener() {
      @Override public void onComplete(AsyncEvent e) {}
      @Override public void onTimeout(AsyncEvent e) {}
      @Override public void onError(AsyncEvent e) {
        if (id == null) {
          abandon(task);
        }
      }
      @Override public void onStartAsync(AsyncEvent e) {}
    });
    if (id != null) {
      resp.setHeader("Location", "/jobs/" + id);
    }
    AtomicBoolean responded = new AtomicBoolean();
    // A job runs on without its client (it is followed by id); a call's client that leaves cancels it.
    Disconnects.Watch watch = id == null ? disconnects.watch(req, () -> abandon(task)) : null;
    if (id != null) {
      timer.schedule(() -> respond(async, responded, null, endpoint, start, new Answer(202,
          Jsons.object().add("status", status(task)).add("id", id).build())), waitMillis,
          TimeUnit.MILLISECONDS);
    }
    task.answer().thenAccept(a -> respond(async, responded, watch, endpoint, start, id == null ? a : withId(a, id)));
  }

  /** The client left: the task is cancelled, or taken off the queue if no worker has it yet. */
  private void abandon(Task task) {
    task.call().cancel();
    if (pool.withdraw(task)) {
      task.finish(PlanService.cancelled());
    }
  }

  private void respond(AsyncContext async, AtomicBoolean responded, Disconnects.Watch watch, String endpoint,
      long start, Answer answer) {
    if (!responded.compareAndSet(false, true)) {
      return;
    }
    try {
      if (watch != null && watch.stop()) {
        ((HttpServletResponse) async.getResponse()).setHeader("Connection", "close");
      }
      finish((HttpServletResponse) async.getResponse(), endpoint, start, answer);
    } catch (IOException | RuntimeException e) {
      // The client went away: nothing to answer.
    } finally {
      try {
        async.complete();
      } catch (RuntimeException e) {
        // Already completed by the container (the connection failed).
      }
    }
  }

  /** 410 for a job whose answer expired, 404 for an id that never was one. */
  private Answer missingJob(String id) {
    boolean gone = jobs.isExpired(id);
    return Answer.error(gone ? 410 : 404, gone ? "expired" : "invalid", gone ? "job-expired" : "no-such-job",
        gone ? "the job's answer has expired" : "no job " + id);
  }

  private void job(HttpServletResponse resp, String id, String endpoint, long start) throws IOException {
    Optional<Task> task = jobs.get(id);
    if (task.isEmpty()) {
      finish(resp, endpoint, start, missingJob(id));
      return;
    }
    Task t = task.get();
    Answer a = t.answer().isDone() ? withId(t.answer().join(), id)
        : new Answer(200, Jsons.object().add("status", status(t)).add("id", id).build());
    finish(resp, endpoint, start, a);
  }

  private void cancel(HttpServletResponse resp, String id, String endpoint, long start) throws IOException {
    Optional<Task> task = jobs.get(id);
    if (task.isEmpty()) {
      finish(resp, endpoint, start, missingJob(id));
      return;
    }
    Task t = task.get();
    if (!t.answer().isDone()) {
      abandon(t);
    }
    finish(resp, endpoint, start, new Answer(200, Jsons.object()
        .add("status", t.answer().isDone() ? t.answer().join().status() : "cancelling").add("id", id).build()));
  }

  private static String status(Task t) {
    return switch (t.state()) {
      case QUEUED -> "queued";
      case RUNNING -> "running";
      case DONE -> t.answer().join().status();
    };
  }

  private static Answer withId(Answer a, String id) {
    return new Answer(a.code(), Jsons.object(a.body()).add("id", id).build());
  }

  private static long waitSeconds(HttpServletRequest req) {
    String prefer = req.getHeader("Prefer");
    if (prefer == null) {
      return 0;
    }
    Matcher m = WAIT.matcher(prefer);
    return m.find() ? Math.min(Long.parseLong(m.group(1)), 600) : 0;
  }

  private void resource(HttpServletResponse resp, String name, String type, String endpoint, long start)
      throws IOException {
    try (InputStream in = ApiServlet.class.getResourceAsStream("/org/pddls/server/" + name)) {
      Http.write(resp, 200, type, new String(in.readAllBytes(), StandardCharsets.UTF_8));
    }
    metrics.request(endpoint, 200, System.nanoTime() - start);
  }

  private void finish(HttpServletResponse resp, String endpoint, long start, Answer answer) throws IOException {
    Http.write(resp, answer);
    metrics.request(endpoint, answer.code(), System.nanoTime() - start);
  }

  private void cors(HttpServletRequest req, HttpServletResponse resp) {
    if (settings.cors().isEmpty()) {
      return;
    }
    String origin = req.getHeader("Origin");
    if (origin != null && origin.equals(settings.cors().get())) {
      resp.setHeader("Access-Control-Allow-Origin", origin);
      resp.setHeader("Vary", "Origin");
      resp.setHeader("Access-Control-Allow-Methods", "GET, POST, DELETE, OPTIONS");
      resp.setHeader("Access-Control-Allow-Headers", "Content-Type, Authorization, Prefer");
      resp.setHeader("Access-Control-Expose-Headers", "Location, Retry-After");
    }
  }

  /** The endpoint's name for metrics and routing: a path template, or {@code other}. */
  private static String endpoint(String path) {
    return switch (path) {
      case "", "/", "/index.html" -> "/";
      case "/plan", "/jobs", "/resolve", "/validate", "/ask", "/health", "/metrics", "/planners", "/openapi.json",
          "/skills", "/domains" -> path;
      default -> oneSegmentUnder(path, "/jobs/") ? "/jobs/{id}"
          : oneSegmentUnder(path, "/skills/") ? "/skills/{iri}"
          : oneSegmentUnder(path, "/domains/") ? "/domains/{name}" : "other";
    };
  }

  /** True for {@code prefix} followed by one non-empty path segment (an IRI in it is percent-encoded). */
  private static boolean oneSegmentUnder(String path, String prefix) {
    return path.startsWith(prefix) && path.length() > prefix.length() && path.indexOf('/', prefix.length()) < 0;
  }
}
