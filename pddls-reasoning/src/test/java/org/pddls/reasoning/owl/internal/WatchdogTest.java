package org.pddls.reasoning.owl.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.time.Duration;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import org.junit.jupiter.api.Test;
import org.pddls.reasoning.owl.ReasoningTimeoutException;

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
}
