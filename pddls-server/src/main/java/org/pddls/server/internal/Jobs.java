package org.pddls.server.internal;

import java.time.Duration;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.UUID;
import java.util.concurrent.ConcurrentHashMap;

/**
 * Jobs by id: a task and when it finished. Answers stay for the expiry after they finish; after that the id
 * is remembered as gone (410) rather than unknown (404).
 */
final class Jobs {

  private final Map<String, Task> live = new ConcurrentHashMap<>();
  private final Map<String, Long> finishedAt = new ConcurrentHashMap<>();
  private final Set<String> expired = ConcurrentHashMap.newKeySet();
  private final long expiryNanos;

  Jobs(Duration expiry) {
    this.expiryNanos = expiry.toNanos();
  }

  String add(Task task) {
    String id = UUID.randomUUID().toString();
    live.put(id, task);
    task.answer().thenRun(() -> finishedAt.put(id, System.nanoTime()));
    return id;
  }

  /** The job, if it is still kept. */
  Optional<Task> get(String id) {
    sweep();
    return Optional.ofNullable(live.get(id));
  }

  boolean isExpired(String id) {
    sweep();
    return expired.contains(id);
  }

  void remove(String id) {
    live.remove(id);
  }

  private void sweep() {
    long now = System.nanoTime();
    finishedAt.forEach((id, at) -> {
      if (now - at > expiryNanos) {
        live.remove(id);
        finishedAt.remove(id);
        expired.add(id);
      }
    });
  }
}
