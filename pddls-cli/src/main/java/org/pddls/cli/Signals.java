package org.pddls.cli;

import sun.misc.Signal;

/**
 * SIGTERM and SIGINT as a request to stop: the handler runs (on its own thread) instead of the JVM's exit, so
 * that a service shuts down gracefully and exits 0.
 */
final class Signals {

  private Signals() {}

  static void onTermination(Runnable stop) {
    for (String name : new String[] {"TERM", "INT"}) {
      try {
        Signal.handle(new Signal(name), s -> new Thread(stop, "pddls-stop").start());
      } catch (IllegalArgumentException e) {
        // The platform has no such signal: the JVM's default stays.
      }
    }
  }
}
