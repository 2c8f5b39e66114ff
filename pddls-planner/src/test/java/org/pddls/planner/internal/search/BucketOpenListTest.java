package org.pddls.planner.internal.search;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** The lazy search's open list pops by key, first-in first-out among equal keys, whatever the keys. */
class BucketOpenListTest {

  @Test
  void popsTheLeastKeyFirstAndEqualKeysInArrivalOrder() {
    BucketOpenList open = new BucketOpenList();
    open.push(3, 30);
    open.push(1, 10);
    open.push(3, 31);
    open.push(1, 11);
    open.push(2.5, 25);
    open.push(0, 0);
    List<Long> popped = new ArrayList<>();
    while (!open.isEmpty()) {
      popped.add(open.pop());
    }
    assertEquals(List.of(0L, 10L, 11L, 25L, 30L, 31L), popped);
  }

  @Test
  void agreesWithASortOfRandomInterleavedPushesAndPops() {
    Random random = new Random(7);
    BucketOpenList open = new BucketOpenList();
    java.util.PriorityQueue<long[]> reference = new java.util.PriorityQueue<>(
        (a, b) -> a[0] != b[0] ? Long.compare(a[0], b[0]) : Long.compare(a[1], b[1]));
    long sequence = 0;
    for (int step = 0; step < 200_000; step++) {
      if (random.nextInt(3) > 0 || open.isEmpty()) {
        int key = random.nextInt(random.nextBoolean() ? 5 : 300);
        open.push(key, sequence);
        reference.add(new long[] {key, sequence++});
      } else {
        assertEquals(reference.poll()[1], open.pop(), "step " + step);
      }
    }
    while (!reference.isEmpty()) {
      assertEquals(reference.poll()[1], open.pop());
    }
    assertTrue(open.isEmpty());
  }

  @Test
  void hugeAndFractionalKeysStayInOrderBesideTheBuckets() {
    BucketOpenList open = new BucketOpenList();
    open.push(1e9, 3);
    open.push(2, 1);
    open.push(2.5, 2);
    open.push(1.5, 0);
    assertEquals(List.of(0L, 1L, 2L, 3L), List.of(open.pop(), open.pop(), open.pop(), open.pop()));
  }
}
