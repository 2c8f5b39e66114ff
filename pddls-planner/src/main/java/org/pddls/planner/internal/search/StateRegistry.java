package org.pddls.planner.internal.search;

import java.util.Arrays;

/**
 * Every state the search has stored, each once: fact bits packed in an arena of longs, numeric values
 * in an arena of doubles, found again through an open-addressing hash table of state ids. A state's
 * id is its index in the arenas; the parent state and the action that reached it give the plan back.
 * There is no object per state, so millions of states cost their bits and a few ints each.
 */
final class StateRegistry {

  private static final int EMPTY = -1;

  private final int words;
  private final int numerics;
  private long[] facts;
  private double[] values;
  private int[] hashes;
  private int[] parents;
  private int[] parentActions;
  private double[] costs;
  private int size;
  private int[] table;
  private int mask;

  StateRegistry(int words, int numerics) {
    this.words = words;
    this.numerics = numerics;
    int capacity = 1024;
    facts = new long[capacity * words];
    values = new double[capacity * numerics];
    hashes = new int[capacity];
    parents = new int[capacity];
    parentActions = new int[capacity];
    costs = new double[capacity];
    table = new int[capacity * 2];
    Arrays.fill(table, EMPTY);
    mask = table.length - 1;
  }

  int size() {
    return size;
  }

  /**
   * The id of the state, stored now if it is new: a new state's id is returned as is, a known one as
   * {@code -(id + 1)}. A new state has no parent until {@link #setParent} is called.
   */
  int insert(long[] state, double[] numericValues) {
    int hash = hash(state, numericValues);
    int slot = hash & mask;
    while (true) {
      int id = table[slot];
      if (id == EMPTY) {
        break;
      }
      if (hashes[id] == hash && equalsStored(id, state, numericValues)) {
        return -(id + 1);
      }
      slot = (slot + 1) & mask;
    }
    int id = size;
    ensureCapacity(id + 1);
    System.arraycopy(state, 0, facts, id * words, words);
    if (numerics > 0) {
      System.arraycopy(numericValues, 0, values, id * numerics, numerics);
    }
    hashes[id] = hash;
    parents[id] = EMPTY;
    parentActions[id] = EMPTY;
    costs[id] = 0;
    size++;
    table[slot] = id;
    if (size * 2 > table.length) {
      rehash();
    }
    return id;
  }

  void load(int id, long[] state, double[] numericValues) {
    System.arraycopy(facts, id * words, state, 0, words);
    if (numerics > 0) {
      System.arraycopy(values, id * numerics, numericValues, 0, numerics);
    }
  }

  void setParent(int id, int parent, int action, double g) {
    parents[id] = parent;
    parentActions[id] = action;
    costs[id] = g;
  }

  double g(int id) {
    return costs[id];
  }

  /** The actions from the initial state to the state. */
  int[] path(int id) {
    IntList reversed = new IntList();
    for (int s = id; parents[s] != EMPTY; s = parents[s]) {
      reversed.add(parentActions[s]);
    }
    int[] plan = new int[reversed.size()];
    for (int i = 0; i < plan.length; i++) {
      plan[i] = reversed.get(plan.length - 1 - i);
    }
    return plan;
  }

  private boolean equalsStored(int id, long[] state, double[] numericValues) {
    int base = id * words;
    for (int w = 0; w < words; w++) {
      if (facts[base + w] != state[w]) {
        return false;
      }
    }
    int vbase = id * numerics;
    for (int v = 0; v < numerics; v++) {
      if (Double.doubleToLongBits(values[vbase + v]) != Double.doubleToLongBits(numericValues[v])) {
        return false;
      }
    }
    return true;
  }

  private int hash(long[] state, double[] numericValues) {
    long h = 0x9E3779B97F4A7C15L;
    for (int w = 0; w < words; w++) {
      h = (h ^ state[w]) * 0xBF58476D1CE4E5B9L;
      h ^= h >>> 31;
    }
    for (int v = 0; v < numerics; v++) {
      h = (h ^ Double.doubleToLongBits(numericValues[v])) * 0x94D049BB133111EBL;
      h ^= h >>> 29;
    }
    h ^= h >>> 32;
    return (int) h;
  }

  private void ensureCapacity(int needed) {
    int capacity = hashes.length;
    if (needed <= capacity) {
      return;
    }
    int grown = (int) Math.min(Integer.MAX_VALUE - 8L, capacity * 2L);
    facts = Arrays.copyOf(facts, Math.multiplyExact(grown, words));
    values = Arrays.copyOf(values, Math.multiplyExact(grown, numerics));
    hashes = Arrays.copyOf(hashes, grown);
    parents = Arrays.copyOf(parents, grown);
    parentActions = Arrays.copyOf(parentActions, grown);
    costs = Arrays.copyOf(costs, grown);
  }

  private void rehash() {
    int[] grown = new int[table.length * 2];
    Arrays.fill(grown, EMPTY);
    int m = grown.length - 1;
    for (int id = 0; id < size; id++) {
      int slot = hashes[id] & m;
      while (grown[slot] != EMPTY) {
        slot = (slot + 1) & m;
      }
      grown[slot] = id;
    }
    table = grown;
    mask = m;
  }
}
