package org.pddls.server.internal;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.LongSupplier;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.server.SkillSource;

/**
 * The planning threads and their queue. Each worker builds its own warm state ({@link Warm}) on its own
 * thread and rebuilds it when the knowledge version changes; a task runs entirely on the worker that took
 * it. The queue is bounded: {@link #offer} refuses when it is full (the servlet answers 503).
 */
public final class WorkerPool {

  private static final org.slf4j.Logger LOG = org.slf4j.LoggerFactory.getLogger(WorkerPool.class);

  private final BlockingQueue<Task> queue;
  private final List<Thread> threads = new ArrayList<>();
  private final CountDownLatch warm;
  private final AtomicInteger running = new AtomicInteger();
  private final List<Path> knowledge;
  private final Optional<SkillSource> skills;
  private final LongSupplier version;
  private volatile boolean stopping;
  private volatile RuntimeException failure;

  WorkerPool(int workers, int maxQueue, List<Path> knowledge, Optional<SkillSource> skills) {
    this.queue = new ArrayBlockingQueue<>(Math.max(1, maxQueue));
    this.warm = new CountDownLatch(workers);
    this.knowledge = List.copyOf(knowledge);
    this.skills = skills;
    this.version = () -> skills.map(SkillSource::version).orElse(0L);
    for (int i = 0; i < workers; i++) {
      Thread t = new Thread(this::work, "pddls-worker-" + i);
      t.setDaemon(true);
      threads.add(t);
    }
  }

  /** Starts the workers and waits until each is warm; the first worker's failure is thrown. */
  void start(Duration within) throws InterruptedException {
    threads.forEach(Thread::start);
    if (!warm.await(within.toMillis(), TimeUnit.MILLISECONDS)) {
      throw new IllegalStateException("the workers did not warm up within " + within.toSeconds() + " s");
    }
    if (failure != null) {
      throw failure;
    }
  }

  boolean offer(Task task) {
    return !stopping && queue.offer(task);
  }

  /** Takes a queued task off the queue (a cancelled job); false when a worker has it already. */
  boolean withdraw(Task task) {
    return queue.remove(task);
  }

  int queued() {
    return queue.size();
  }

  int running() {
    return running.get();
  }

  int workers() {
    return threads.size();
  }

  /** Stops taking work; waits up to {@code grace} for running tasks, then cancels what is left. */
  public void stop(Duration grace) {
    stopping = true;
    List<Task> left = new ArrayList<>();
    queue.drainTo(left);
    left.forEach(t -> t.finish(PlanService.cancelled()));
    long until = System.nanoTime() + grace.toNanos();
    while (running.get() > 0 && System.nanoTime() < until) {
      sleep(20);
    }
    threads.forEach(Thread::interrupt);
  }

  private void work() {
    Warm state;
    try {
      state = Warm.build(knowledge, skills, version.getAsLong(), ErrorHandler.silent());
    } catch (RuntimeException e) {
      failure = e;
      warm.countDown();
      return;
    }
    warm.countDown();
    while (!stopping) {
      Task task;
      try {
        task = queue.poll(200, TimeUnit.MILLISECONDS);
      } catch (InterruptedException e) {
        return;
      }
      if (task == null) {
        continue;
      }
      long v = version.getAsLong();
      if (v != state.version()) {
        try {
          state = Warm.build(knowledge, skills, v, ErrorHandler.silent());
        } catch (RuntimeException e) {
          LOG.warn("rebuilding the warm state failed: {}", e.getMessage());
        }
      }
      running.incrementAndGet();
      try {
        task.run(state);
      } finally {
        running.decrementAndGet();
        Thread.interrupted();
      }
    }
  }

  private static void sleep(long ms) {
    try {
      Thread.sleep(ms);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
    }
  }
}
