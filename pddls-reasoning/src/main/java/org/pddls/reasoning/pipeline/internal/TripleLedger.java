package org.pddls.reasoning.pipeline.internal;

import java.util.AbstractMap;
import java.util.AbstractSet;
import java.util.Arrays;
import java.util.Iterator;
import java.util.Map;
import java.util.NoSuchElementException;
import java.util.Set;
import org.apache.jena.graph.Triple;
import org.pddls.reasoning.pipeline.Provenance;

/**
 * The pipeline's provenance ledger: triple → provenance in order of entry, as a map that only grows. Not a
 * {@code LinkedHashMap<Triple, ...>}: Jena's {@code Triple.hashCode} ({@code s>>1 ^ p ^ o<<1}) gives the
 * 177,665 {@code Pillar_i insertable Hole_j} triples of the scaled pegs and holes (N = 1000) some 34,000
 * distinct values, so a hash map's bins filled up and turned into trees of keys that do not compare, and
 * entering and looking up the established facts took most of a second. Here the three nodes' hashes are
 * combined by multiplication with an odd constant and finalized (MurmurHash3's fmix32), into an
 * open-addressing table of indexes into arrays kept in entry order.
 */
final class TripleLedger extends AbstractMap<Triple, Provenance> {

  private static final int EMPTY = -1;

  private Triple[] keys = new Triple[64];
  private Provenance[] values = new Provenance[64];
  private int size;
  private int[] table = emptyTable(128);

  /** The provenance of {@code t}, or null. */
  @Override
  public Provenance get(Object key) {
    if (!(key instanceof Triple t)) {
      return null;
    }
    int i = find(t, hash(t));
    return i < 0 ? null : values[i];
  }

  @Override
  public boolean containsKey(Object key) {
    return get(key) != null;
  }

  /** Enters {@code t} unless it is there; returns the provenance it had (null: entered now). */
  @Override
  public Provenance putIfAbsent(Triple t, Provenance p) {
    if (p == null) {
      throw new NullPointerException("provenance");
    }
    int h = hash(t);
    int i = find(t, h);
    if (i >= 0) {
      return values[i];
    }
    if (size == keys.length) {
      keys = Arrays.copyOf(keys, size * 2);
      values = Arrays.copyOf(values, size * 2);
    }
    keys[size] = t;
    values[size] = p;
    insert(size, h);
    size++;
    if (size * 2 > table.length) {
      rehash(table.length * 2);
    }
    return null;
  }

  /** Sets the provenance of a triple already entered, or enters it. */
  @Override
  public Provenance put(Triple t, Provenance p) {
    int i = find(t, hash(t));
    if (i < 0) {
      return putIfAbsent(t, p);
    }
    Provenance old = values[i];
    values[i] = p;
    return old;
  }

  @Override
  public int size() {
    return size;
  }

  @Override
  public Set<Map.Entry<Triple, Provenance>> entrySet() {
    return new AbstractSet<>() {
      @Override
      public Iterator<Map.Entry<Triple, Provenance>> iterator() {
        return new Iterator<>() {
          private int next;

          @Override
          public boolean hasNext() {
            return next < size;
          }

          @Override
          public Map.Entry<Triple, Provenance> next() {
            if (next >= size) {
              throw new NoSuchElementException();
            }
            int i = next++;
            return new SimpleImmutableEntry<>(keys[i], values[i]);
          }
        };
      }

      @Override
      public int size() {
        return size;
      }
    };
  }

  private int find(Triple t, int h) {
    int mask = table.length - 1;
    for (int slot = h & mask; ; slot = (slot + 1) & mask) {
      int i = table[slot];
      if (i == EMPTY) {
        return -1;
      }
      if (keys[i].equals(t)) {
        return i;
      }
    }
  }

  private void insert(int index, int h) {
    int mask = table.length - 1;
    int slot = h & mask;
    while (table[slot] != EMPTY) {
      slot = (slot + 1) & mask;
    }
    table[slot] = index;
  }

  private void rehash(int capacity) {
    table = emptyTable(capacity);
    for (int i = 0; i < size; i++) {
      insert(i, hash(keys[i]));
    }
  }

  private static int[] emptyTable(int capacity) {
    int[] t = new int[capacity];
    Arrays.fill(t, EMPTY);
    return t;
  }

  static int hash(Triple t) {
    int h = t.getSubject().hashCode();
    h = h * 0x9E3779B9 + t.getPredicate().hashCode();
    h = h * 0x9E3779B9 + t.getObject().hashCode();
    h ^= h >>> 16;
    h *= 0x85EBCA6B;
    h ^= h >>> 13;
    h *= 0xC2B2AE35;
    return h ^ (h >>> 16);
  }
}
