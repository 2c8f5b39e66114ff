package org.pddls.server.internal;

import java.time.Duration;
import java.util.Optional;
import java.util.concurrent.ScheduledExecutorService;
import org.pddls.server.ServerSettings;
import org.pddls.server.SkillSource;

/** What a running server is made of besides Jetty: the workers, the servlet, the metrics and the timer. */
public record ServerParts(WorkerPool pool, ApiServlet servlet, Metrics metrics, ScheduledExecutorService timer) {

  /** Starts the workers (each warms its resolver) and makes the servlet. */
  public static ServerParts create(ServerSettings settings, Optional<SkillSource> skills,
      ScheduledExecutorService timer) {
    WorkerPool pool = new WorkerPool(settings.workers(), settings.maxQueue(), settings.knowledge(), skills);
    try {
      pool.start(Duration.ofMinutes(5));
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      throw new IllegalStateException("interrupted while the workers warmed up", e);
    }
    Metrics metrics = new Metrics();
    return new ServerParts(pool, new ApiServlet(settings, skills, pool, metrics, timer), metrics, timer);
  }
}
