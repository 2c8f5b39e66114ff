package org.pddls.server;

import java.net.URI;
import java.time.Duration;
import java.util.Optional;
import java.util.concurrent.ScheduledThreadPoolExecutor;
import org.apache.jena.fuseki.main.FusekiServer;
import org.eclipse.jetty.http.UriCompliance;
import org.eclipse.jetty.server.Connector;
import org.eclipse.jetty.server.HttpConnectionFactory;
import org.eclipse.jetty.server.ServerConnector;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.SourceSpan;
import org.pddls.repository.SkillRepository;
import org.pddls.server.internal.ApiServlet;
import org.pddls.server.internal.ReadOnlyDataset;
import org.pddls.server.internal.ServerParts;

/**
 * The PDDLS planning service: Fuseki's Jetty with the PDDLS endpoints ({@code /plan}, {@code /jobs},
 * {@code /resolve}, {@code /validate}, {@code /ask}, {@code /planners}, {@code /health}, {@code /metrics},
 * {@code /openapi.json}, {@code /skills}, {@code /domains}, {@code /}) as servlets, an embedded skill repository's
 * dataset published read-only by Fuseki ({@code /repo/sparql}, {@code /repo/data}), and a pool of workers each
 * with its own warm resolver.
 * {@link #start} returns once every worker is warm and the port is open; {@link #close} stops gracefully.
 */
public final class PlanningServer implements AutoCloseable {

  private final FusekiServer server;
  private final ServerParts parts;
  private final ServerSettings settings;
  private final URI uri;

  private PlanningServer(FusekiServer server, ServerParts parts, ServerSettings settings, URI uri) {
    this.server = server;
    this.parts = parts;
    this.settings = settings;
    this.uri = uri;
  }

  /** Starts a server without a skill repository: requests carry their domains. */
  public static PlanningServer start(ServerSettings settings) {
    return start(settings, Optional.empty());
  }

  /**
   * Starts the server.
   *
   * @param skills where requests without domains find them, if anywhere
   * @throws InputException {@code serve-open-bind} for a non-loopback address without a token, or the
   *     knowledge files' errors
   */
  public static PlanningServer start(ServerSettings settings, Optional<SkillSource> skills) {
    if (!settings.loopbackOnly() && settings.token().isEmpty()) {
      throw new InputException(Diagnostic.error(new SourceSpan("--bind", 0, 0, 0, 0), "serve-open-bind",
          "refusing to listen on " + settings.bind() + " without a token: anyone who reaches it could use it",
          "give --token-file FILE (clients send Authorization: Bearer TOKEN), or bind 127.0.0.1"));
    }
    ScheduledThreadPoolExecutor timer = new ScheduledThreadPoolExecutor(1, r -> {
      Thread t = new Thread(r, "pddls-timer");
      t.setDaemon(true);
      return t;
    });
    // Each request's limit timer is cancelled when it is answered: gone from the queue at once, not at its time.
    timer.setRemoveOnCancelPolicy(true);
    ServerParts parts = ServerParts.create(settings, skills, timer);
    ApiServlet api = parts.servlet();
    FusekiServer.Builder builder = FusekiServer.create().port(settings.port()).enableCors(false).enablePing(false)
        .enableStats(false).enableMetrics(false).verbose(false);
    for (String path : new String[] {"", "/index.html", "/plan", "/jobs", "/jobs/*", "/resolve", "/validate",
        "/ask", "/health", "/metrics", "/planners", "/openapi.json", "/skills", "/skills/*", "/domains",
        "/domains/*"}) {
      builder.addServlet(path, api);
    }
    // An embedded repository's dataset, read-only: SPARQL query and Graph Store reads, no update.
    skills.flatMap(SkillSource::repository).flatMap(SkillRepository::localDataset)
        .ifPresent(dataset -> builder.add("/repo", ReadOnlyDataset.service(dataset, settings.maxTimeout())));
    FusekiServer server = builder.build();
    for (Connector c : server.getJettyServer().getConnectors()) {
      if (c instanceof ServerConnector sc) {
        sc.setHost(settings.bind());
        sc.setIdleTimeout(settings.idleTimeout().toMillis());
        // GET /skills/{iri}: an IRI in one path segment has its slashes percent-encoded (%2F).
        HttpConnectionFactory http = sc.getConnectionFactory(HttpConnectionFactory.class);
        if (http != null) {
          http.getHttpConfiguration().setUriCompliance(UriCompliance.DEFAULT.with("pddls-iri-segments",
              UriCompliance.Violation.AMBIGUOUS_PATH_SEPARATOR));
        }
      }
    }
    server.start();
    int port = server.getHttpPort();
    for (Connector c : server.getJettyServer().getConnectors()) {
      if (c instanceof ServerConnector sc && sc.getLocalPort() > 0) {
        port = sc.getLocalPort();
      }
    }
    String host = settings.bind().contains(":") ? "[" + settings.bind() + "]" : settings.bind();
    return new PlanningServer(server, parts, settings, URI.create("http://" + host + ":" + port + "/"));
  }

  /** Where it listens: {@code http://HOST:PORT/}. */
  public URI uri() {
    return uri;
  }

  public int port() {
    return uri.getPort();
  }

  /** Blocks until the server stops. */
  public void join() {
    server.join();
  }

  /**
   * Stops accepting work, lets running requests finish within the settings' grace period, cancels the rest,
   * and closes the port.
   */
  @Override
  public void close() {
    parts.servlet().drain();
    parts.pool().stop(settings.shutdownGrace());
    // Answers already computed still need a moment to be written.
    sleep(Duration.ofMillis(100));
    server.stop();
    parts.timer().shutdownNow();
  }

  private static void sleep(Duration d) {
    try {
      Thread.sleep(d.toMillis());
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
    }
  }
}
