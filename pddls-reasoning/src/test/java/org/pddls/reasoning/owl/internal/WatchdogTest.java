package org.pddls.reasoning.owl.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.pddls.reasoning.owl.ReasoningTimeoutException;
import org.semanticweb.owlapi.reasoner.ReasonerInterruptedException;

/**
 * A task that ignores the interrupt (as the OWL API's mapping and indexes do) is left running at its timeout,
 * and no later task of the same watchdog runs beside it: the ontology is never used by two threads at once.
 */
class WatchdogTest {

  @Test
  void aTaskDeafToTheInterruptIsLeftAndTheNextWaitsForIt() throws Exception {
    CountDownLatch release = new CountDownLatch(1);
    Callable<String> deaf = () -> {
      while (true) {
        try {
          if (release.await(10, TimeUnit.MILLISECONDS)) {
            return "done";
          }
        } catch (InterruptedException e) {
          // goes on, as a library that never looks at the interrupt does
        }
      }
    };
    Watchdog watchdog = new Watchdog();
    ReasoningTimeoutException first =
        assertThrows(ReasoningTimeoutException.class, () -> watchdog.run("deaf", Duration.ofMillis(50), () -> {}, deaf));
    assertEquals("reasoning-timeout", first.errors().get(0).code());

    AtomicBoolean ran = new AtomicBoolean();
    assertThrows(ReasoningTimeoutException.class, () -> watchdog.run("next", Duration.ofMillis(50), () -> {}, () -> {
      ran.set(true);
      return null;
    }));
    assertFalse(ran.get(), "a task ran while the one left at its timeout still ran");

    release.countDown();
    assertEquals("ok", watchdog.run("after", Duration.ofSeconds(30), () -> {}, () -> "ok"));
  }

  /**
   * HermiT forgets an interrupt that comes between two of its reasoning tasks. A task that missed the first
   * interrupt is interrupted again, so the next call does not wait for the whole of its work.
   */
  @Test
  void aTaskThatMissedTheInterruptIsInterruptedAgain() {
    AtomicInteger interrupts = new AtomicInteger();
    AtomicBoolean stopped = new AtomicBoolean();
    Callable<String> missesTheFirst = () -> {
      long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
      while (System.nanoTime() < end) {
        if (interrupts.get() >= 2) {
          stopped.set(true);
          throw new ReasonerInterruptedException("stopped");
        }
        Thread.onSpinWait();
      }
      return "ran to its end";
    };
    Watchdog watchdog = new Watchdog();
    assertThrows(ReasoningTimeoutException.class,
        () -> watchdog.run("long", Duration.ofMillis(50), interrupts::incrementAndGet, missesTheFirst));

    assertEquals("ok", watchdog.run("next", Duration.ofSeconds(20), () -> {}, () -> "ok"));
    assertTrue(stopped.get(), "the left task was not stopped by a second interrupt");
  }
}
