package org.pddls.server;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;

/**
 * How a {@link PlanningServer} listens and what it bounds. Immutable; build with {@link #builder()}. The
 * defaults are those of {@code pddls serve}: 127.0.0.1:8080, one worker per core, 16 MiB bodies, 64 queued
 * requests, 30 s per request (at most 300 s), job results kept 10 minutes, 10 s to finish on shutdown.
 *
 * @param bind the address to listen on
 * @param port the TCP port; 0 lets the system choose
 * @param workers planning threads, each with its own warm resolver
 * @param maxBody the largest request body accepted, in bytes (413 above)
 * @param maxQueue requests waiting for a worker before new ones get 503
 * @param token the bearer token writes need; none means writes need none (loopback only)
 * @param cors the one origin allowed cross-origin requests; none means no CORS headers at all
 * @param knowledge the server's warm knowledge files, read once per worker
 * @param defaultTimeout a request's limit when it names none
 * @param maxTimeout the largest limit a request may ask for
 * @param jobExpiry how long a finished job's answer stays (410 after)
 * @param shutdownGrace how long running requests may finish on shutdown before they are cancelled
 * @param idleTimeout how long a connection may stay silent (slow clients)
 */
public record ServerSettings(
    String bind,
    int port,
    int workers,
    long maxBody,
    int maxQueue,
    Optional<String> token,
    Optional<String> cors,
    List<Path> knowledge,
    Duration defaultTimeout,
    Duration maxTimeout,
    Duration jobExpiry,
    Duration shutdownGrace,
    Duration idleTimeout) {

  public static final String LOOPBACK = "127.0.0.1";

  public ServerSettings {
    Objects.requireNonNull(bind, "bind");
    Objects.requireNonNull(token, "token");
    Objects.requireNonNull(cors, "cors");
    knowledge = List.copyOf(knowledge);
    if (port < 0 || port > 65535) {
      throw new IllegalArgumentException("port must be 0 to 65535: " + port);
    }
    if (workers < 1) {
      throw new IllegalArgumentException("workers must be at least 1: " + workers);
    }
    if (maxBody < 1) {
      throw new IllegalArgumentException("maxBody must be positive: " + maxBody);
    }
    if (maxQueue < 0) {
      throw new IllegalArgumentException("maxQueue must not be negative: " + maxQueue);
    }
    for (Duration d : List.of(defaultTimeout, maxTimeout, jobExpiry, shutdownGrace, idleTimeout)) {
      if (d.isNegative() || d.isZero()) {
        throw new IllegalArgumentException("durations must be positive: " + d);
      }
    }
  }

  /** Whether {@link #bind()} is a loopback address (the only ones served without a token). */
  public boolean loopbackOnly() {
    return bind.equals(LOOPBACK) || bind.equals("localhost") || bind.equals("::1") || bind.startsWith("127.");
  }

  public static Builder builder() {
    return new Builder();
  }

  /** Builds {@link ServerSettings}; not thread-safe. */
  public static final class Builder {
    private String bind = LOOPBACK;
    private int port = 8080;
    private int workers = Runtime.getRuntime().availableProcessors();
    private long maxBody = 16L << 20;
    private int maxQueue = 64;
    private String token;
    private String cors;
    private final List<Path> knowledge = new ArrayList<>();
    private Duration defaultTimeout = Duration.ofSeconds(30);
    private Duration maxTimeout = Duration.ofSeconds(300);
    private Duration jobExpiry = Duration.ofMinutes(10);
    private Duration shutdownGrace = Duration.ofSeconds(10);
    private Duration idleTimeout = Duration.ofSeconds(30);

    private Builder() {}

    public Builder bind(String value) {
      bind = Objects.requireNonNull(value, "bind");
      return this;
    }

    public Builder port(int value) {
      port = value;
      return this;
    }

    public Builder workers(int value) {
      workers = value;
      return this;
    }

    public Builder maxBody(long bytes) {
      maxBody = bytes;
      return this;
    }

    public Builder maxQueue(int value) {
      maxQueue = value;
      return this;
    }

    public Builder token(String value) {
      token = value;
      return this;
    }

    public Builder cors(String origin) {
      cors = origin;
      return this;
    }

    public Builder knowledge(Path file) {
      knowledge.add(Objects.requireNonNull(file, "file"));
      return this;
    }

    public Builder defaultTimeout(Duration value) {
      defaultTimeout = value;
      return this;
    }

    public Builder maxTimeout(Duration value) {
      maxTimeout = value;
      return this;
    }

    public Builder jobExpiry(Duration value) {
      jobExpiry = value;
      return this;
    }

    public Builder shutdownGrace(Duration value) {
      shutdownGrace = value;
      return this;
    }

    public Builder idleTimeout(Duration value) {
      idleTimeout = value;
      return this;
    }

    public ServerSettings build() {
      return new ServerSettings(bind, port, workers, maxBody, maxQueue, Optional.ofNullable(token),
          Optional.ofNullable(cors), knowledge, defaultTimeout, maxTimeout, jobExpiry, shutdownGrace, idleTimeout);
    }
  }
}
