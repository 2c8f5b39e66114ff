package org.pddls.planner.internal.search;

import java.util.Arrays;

/**
 * A binary min-heap of search entries ordered by (primary key, secondary key, insertion order): the
 * insertion order makes ties first-in first-out, hence the search deterministic. The payload is a
 * long the search packs as it likes (a state id, or a parent state and an action).
 */
final class OpenList {

  private double[] primary = new double[1024];
  private double[] secondary = new double[1024];
  private long[] order = new long[1024];
  private long[] payload = new long[1024];
  private int size;
  private long inserted;

  boolean isEmpty() {
    return size == 0;
  }

  void push(double key, double tieBreak, long value) {
    if (size == primary.length) {
      int grown = size * 2;
      primary = Arrays.copyOf(primary, grown);
      secondary = Arrays.copyOf(secondary, grown);
      order = Arrays.copyOf(order, grown);
      payload = Arrays.copyOf(payload, grown);
    }
    long seq = inserted++;
    int i = size++;
    while (i > 0) {
      int parent = (i - 1) >>> 1;
      if (!less(key, tieBreak, seq, parent)) {
        break;
      }
      move(parent, i);
      i = parent;
    }
    primary[i] = key;
    secondary[i] = tieBreak;
    order[i] = seq;
    payload[i] = value;
  }

  /** The key of the least entry; the caller checks {@link #isEmpty()} first. */
  double peekKey() {
    return primary[0];
  }

  /** The payload of the least entry, removed. */
  long pop() {
    long top = payload[0];
    int last = --size;
    if (last > 0) {
      double key = primary[last];
      double tie = secondary[last];
      long seq = order[last];
      long value = payload[last];
      int i = 0;
      while (true) {
        int child = 2 * i + 1;
        if (child >= last) {
          break;
        }
        if (child + 1 < last && lessAt(child + 1, child)) {
          child++;
        }
        if (!less(primary[child], secondary[child], order[child], key, tie, seq)) {
          break;
        }
        move(child, i);
        i = child;
      }
      primary[i] = key;
      secondary[i] = tie;
      order[i] = seq;
      payload[i] = value;
    }
    return top;
  }

  private boolean less(double key, double tie, long seq, int at) {
    return less(key, tie, seq, primary[at], secondary[at], order[at]);
  }

  private boolean lessAt(int a, int b) {
    return less(primary[a], secondary[a], order[a], primary[b], secondary[b], order[b]);
  }

  private static boolean less(double k1, double t1, long s1, double k2, double t2, long s2) {
    if (k1 != k2) {
      return k1 < k2;
    }
    if (t1 != t2) {
      return t1 < t2;
    }
    return s1 < s2;
  }

  private void move(int from, int to) {
    primary[to] = primary[from];
    secondary[to] = secondary[from];
    order[to] = order[from];
    payload[to] = payload[from];
  }
}
