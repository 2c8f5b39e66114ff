package org.pddls.planner.internal;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.concurrent.atomic.AtomicBoolean;
import org.junit.jupiter.api.Test;

class DeadlineWithinTest {

  @Test
  void aShareEndsAtTheEarlierOfItsSliceAndTheDeadline() {
    Deadline call = Deadline.after(Duration.ofHours(1));
    assertTrue(call.within(Duration.ZERO).passed(), "a slice of nothing has passed at once");
    assertFalse(call.within(Duration.ofMinutes(10)).passed());
    assertTrue(call.within(Duration.ofMinutes(10)).remaining().compareTo(Duration.ofMinutes(10)) <= 0);
    assertTrue(call.within(Duration.ofHours(5)).remaining().compareTo(Duration.ofHours(1)) <= 0,
        "never later than the call's own deadline");
  }

  @Test
  void aShareIsCancelledWithItsCall() {
    AtomicBoolean cancelled = new AtomicBoolean();
    Deadline share = Deadline.after(Duration.ofHours(1), cancelled::get).within(Duration.ofMinutes(10));
    assertFalse(share.passed());
    cancelled.set(true);
    assertTrue(share.passed());
    assertTrue(share.cancelled());
  }
}
