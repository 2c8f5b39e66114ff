package org.pddls.planner.internal.search;

import java.util.Arrays;

/**
 * The lazy search's open list: entries (a parent state and an action packed in a long) by their
 * parent's h, first-in first-out among equal h. Greedy h_FF values are small whole numbers, so entries
 * go into one bucket per value — 8 bytes an entry and O(1) per operation, where a heap of (key, tie,
 * order, payload) needs four times the memory and O(log n): on tasks with hundreds of successors per state
 * the open lists hold tens of millions of entries. Keys that
 * are not small whole numbers (numeric goals can make h fractional) go to a heap beside the buckets.
 */
final class BucketOpenList {

  private static final int MAX_BUCKET = 1 << 16;

  private long[][] buckets = new long[64][];
  private int[] heads = new int[64];
  private int[] tails = new int[64];
  private int lowest = Integer.MAX_VALUE;
  private long bucketed;
  private final OpenList overflow = new OpenList();

  boolean isEmpty() {
    return bucketed == 0 && overflow.isEmpty();
  }

  void push(double key, long value) {
    int bucket = (int) key;
    if (bucket != key || bucket < 0 || bucket >= MAX_BUCKET) {
      overflow.push(key, 0, value);
      return;
    }
    if (bucket >= buckets.length) {
      int grown = Math.max(bucket + 1, buckets.length * 2);
      buckets = Arrays.copyOf(buckets, grown);
      heads = Arrays.copyOf(heads, grown);
      tails = Arrays.copyOf(tails, grown);
    }
    long[] entries = buckets[bucket];
    if (entries == null) {
      entries = buckets[bucket] = new long[16];
    } else if (tails[bucket] == entries.length) {
      int live = tails[bucket] - heads[bucket];
      // Reuse the consumed front before growing: a bucket is a FIFO that is pushed and popped at once.
      long[] target = live * 2 <= entries.length ? entries : new long[entries.length * 2];
      System.arraycopy(entries, heads[bucket], target, 0, live);
      entries = buckets[bucket] = target;
      heads[bucket] = 0;
      tails[bucket] = live;
    }
    entries[tails[bucket]++] = value;
    bucketed++;
    lowest = Math.min(lowest, bucket);
  }

  /** The payload of the least entry, removed; the caller checks {@link #isEmpty()} first. */
  long pop() {
    if (bucketed > 0) {
      while (heads[lowest] == tails[lowest]) {
        lowest++;
      }
    }
    if (bucketed == 0 || (!overflow.isEmpty() && overflow.peekKey() < lowest)) {
      return overflow.pop();
    }
    long value = buckets[lowest][heads[lowest]++];
    bucketed--;
    if (heads[lowest] == tails[lowest]) {
      heads[lowest] = 0;
      tails[lowest] = 0;
      if (bucketed == 0) {
        lowest = Integer.MAX_VALUE;
      }
    }
    return value;
  }
}
