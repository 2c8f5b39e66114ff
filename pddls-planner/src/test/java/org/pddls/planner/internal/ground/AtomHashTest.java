package org.pddls.planner.internal.ground;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.HashSet;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.pddls.planner.internal.Deadline;

/** Structured atoms spread over the hash space, and the table finds each one again. */
class AtomHashTest {

  @Test
  void binaryAtomsOverManyObjectsDoNotCollide() {
    // (on x y) for 500 x 500 objects: 31·x + y would give about 16,000 values for 250,000 atoms.
    Set<Integer> hashes = new HashSet<>();
    for (int x = 0; x < 500; x++) {
      for (int y = 0; y < 500; y++) {
        hashes.add(AtomHash.of(new int[] {3, x, y}));
      }
    }
    assertTrue(hashes.size() > 249_000, hashes.size() + " distinct hashes");
  }

  @Test
  void theTableInternsEachAtomOnce() {
    AtomTable table = new AtomTable(Deadline.none());
    for (int x = 0; x < 300; x++) {
      for (int y = 0; y < 300; y++) {
        assertEquals(x * 300 + y, table.intern(new int[] {1, x, y}));
      }
    }
    assertEquals(90_000, table.size());
    assertEquals(12_345, table.find(new int[] {1, 41, 45}));
    assertEquals(12_345, table.intern(new int[] {1, 41, 45}));
    assertEquals(-1, table.find(new int[] {2, 41, 45}));
    assertEquals(-1, table.find(new int[] {1, 41}));
  }

  @Test
  void aPassedDeadlineStopsInterning() {
    AtomTable table = new AtomTable(Deadline.after(Duration.ofNanos(1)));
    org.junit.jupiter.api.Assertions.assertThrows(Deadline.Exceeded.class, () -> {
      for (int x = 0; x < 100_000; x++) {
        table.intern(new int[] {1, x});
      }
    });
  }
}
