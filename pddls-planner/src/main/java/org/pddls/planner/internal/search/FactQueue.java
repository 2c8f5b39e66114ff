package org.pddls.planner.internal.search;

import java.util.Arrays;

/**
 * The priority queue of (cost, fact) of the relaxed exploration; duplicates allowed, stale entries
 * skipped by the reader. With integral costs it starts as a bucket queue (push and pop in constant
 * time, like Fast Downward's adaptive queue), else it is a binary heap; it turns into a heap for the
 * rest of an exploration when a cost lies far above the current one (h_add sums grow large and sparse,
 * and scanning empty buckets would cost more than the heap). Costs popped never decrease, which the
 * bucket queue relies on: every cost pushed is at least the last cost popped.
 */
final class FactQueue {

  /** The widest spread of pending costs that stays in buckets. */
  private static final int SPAN = 1024;

  private final boolean integral;
  private boolean buckets;
  // Heap mode.
  private double[] keys = new double[256];
  private int[] facts = new int[256];
  private int size;
  // Bucket mode: singly linked entries per integral cost.
  private int[] head = new int[64];
  private int[] next = new int[256];
  private int cursor;
  private int[] scratchFacts = new int[0];
  private double[] scratchKeys = new double[0];
  private int highest;

  FactQueue(boolean integral) {
    this.integral = integral;
    this.buckets = integral;
    Arrays.fill(head, -1);
  }

  boolean isEmpty() {
    if (!buckets) {
      return size == 0;
    }
    while (cursor <= highest && head[cursor] < 0) {
      cursor++;
    }
    return cursor > highest;
  }

  void clear() {
    if (buckets) {
      Arrays.fill(head, 0, Math.min(head.length, highest + 1), -1);
    }
    cursor = 0;
    highest = -1;
    size = 0;
    buckets = integral;
  }

  private void toHeap() {
    if (scratchFacts.length < size) {
      scratchFacts = new int[facts.length];
      scratchKeys = new double[facts.length];
    }
    int n = 0;
    for (int b = cursor; b <= highest; b++) {
      for (int e = head[b]; e >= 0; e = next[e]) {
        scratchKeys[n] = b;
        scratchFacts[n++] = facts[e];
      }
      head[b] = -1;
    }
    buckets = false;
    size = 0;
    for (int i = 0; i < n; i++) {
      push(scratchKeys[i], scratchFacts[i]);
    }
  }

  void push(double key, int fact) {
    if (size == facts.length) {
      keys = Arrays.copyOf(keys, size * 2);
      facts = Arrays.copyOf(facts, size * 2);
      next = Arrays.copyOf(next, size * 2);
    }
    if (buckets && key - cursor > SPAN) {
      toHeap();
    }
    if (buckets) {
      int bucket = (int) key;
      if (bucket >= head.length) {
        int old = head.length;
        head = Arrays.copyOf(head, Math.max(bucket + 1, old * 2));
        Arrays.fill(head, old, head.length, -1);
      }
      int entry = size++;
      facts[entry] = fact;
      next[entry] = head[bucket];
      head[bucket] = entry;
      if (bucket > highest) {
        highest = bucket;
      }
      return;
    }
    int i = size++;
    while (i > 0) {
      int parent = (i - 1) >>> 1;
      if (keys[parent] <= key) {
        break;
      }
      keys[i] = keys[parent];
      facts[i] = facts[parent];
      i = parent;
    }
    keys[i] = key;
    facts[i] = fact;
  }

  /** The least cost; only after {@link #isEmpty()} answered false. */
  double topKey() {
    return buckets ? cursor : keys[0];
  }

  int topFact() {
    return buckets ? facts[head[cursor]] : facts[0];
  }

  void pop() {
    if (buckets) {
      head[cursor] = next[head[cursor]];
      return;
    }
    int last = --size;
    if (last == 0) {
      return;
    }
    double key = keys[last];
    int fact = facts[last];
    int i = 0;
    while (true) {
      int child = 2 * i + 1;
      if (child >= last) {
        break;
      }
      if (child + 1 < last && keys[child + 1] < keys[child]) {
        child++;
      }
      if (keys[child] >= key) {
        break;
      }
      keys[i] = keys[child];
      facts[i] = facts[child];
      i = child;
    }
    keys[i] = key;
    facts[i] = fact;
  }
}
