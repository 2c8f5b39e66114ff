package org.pddls.cli;

import java.util.Set;
import java.util.concurrent.CountDownLatch;
import org.apache.jena.sys.JenaSystem;

/**
 * For the commands that read knowledge, initializes Jena on a daemon thread while the main thread sets up
 * picocli and parses the options: on a cold start that initialization is a large part of the run, and the
 * second core is otherwise mostly idle then. Only classes are prepared, nothing of the command's own, and class
 * initialization is thread-safe (a thread that needs a class another is initializing waits for it).
 *
 * <p>The OWL API and HermiT are preloaded after Jena only when the {@code --kb} files look like they need
 * them ({@link OwlNeedHint}): knowledge in the structural fragment (IBM's demo2 and the like) is answered
 * without them, and starting them anyway took CPU time the main thread needed on a 2-core machine, while for
 * knowledge that needs HermiT the preload overlaps their start with the command's own.
 *
 * <p>Jena needs more: {@code JenaSystem.init()} marks itself done when it starts, so a thread calling it while
 * another is still in it would go on with Jena half set up. Hence {@link #awaitJena()}, which every command
 * calls before it does anything (the options are parsed by then, and picocli's set-up and parsing touch no
 * Jena class); nothing before it uses Jena. Whatever fails here fails again, and is reported, where the
 * command itself meets it.
 */
final class StartupPreload {

  private static final Set<String> READ_KNOWLEDGE = Set.of("resolve", "plan", "ask");

  /** Counted down once Jena's initialization on the preload thread has ended; null when none was started. */
  private static volatile CountDownLatch jena;

  private StartupPreload() {}

  static void startFor(String[] args) {
    if (args.length == 0 || !READ_KNOWLEDGE.contains(args[0])) {
      return;
    }
    jena = new CountDownLatch(1);
    Thread t = new Thread(() -> prepare(args), "pddls-preload");
    t.setDaemon(true);
    t.start();
  }

  /** Returns once Jena's initialization on the preload thread, if one was started, has ended. */
  static void awaitJena() {
    CountDownLatch started = jena;
    if (started == null) {
      return;
    }
    boolean interrupted = false;
    while (true) {
      try {
        started.await();
        break;
      } catch (InterruptedException e) {
        interrupted = true;
      }
    }
    if (interrupted) {
      Thread.currentThread().interrupt();
    }
  }

  private static void prepare(String[] args) {
    try {
      JenaSystem.init();
    } catch (RuntimeException | LinkageError e) {
      // The command meets the same problem where it can report it.
    } finally {
      jena.countDown();
    }
    if (OwlNeedHint.needsOwl(args)) {
      OwlPreload.run();
    }
  }
}
