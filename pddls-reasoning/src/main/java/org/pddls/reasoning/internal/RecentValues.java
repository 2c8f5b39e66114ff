package org.pddls.reasoning.internal;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.function.Function;

/**
 * The values of the last keys asked, at most a fixed number, the least recently used dropped first: for pure
 * functions that a warm resolver asks again on every call with the same few keys (a rule's check, its
 * rewritten algebra, its place in a file). The value is computed outside the lock, so two threads may both
 * compute one; being a function of its key, it is the same value either way. Thread-safe.
 */
public final class RecentValues<K, V> {

  private final Map<K, V> kept;

  public RecentValues(int size) {
    if (size < 1) {
      throw new IllegalArgumentException("size must be positive: " + size);
    }
    this.kept = new LinkedHashMap<>(2 * size, 0.75f, true) {
      private static final long serialVersionUID = 1L;

      @Override
      protected boolean removeEldestEntry(Map.Entry<K, V> eldest) {
        return size() > size;
      }
    };
  }

  /** The value kept for {@code key}, or {@code compute}'s, kept from now on; {@code compute} gives no null. */
  public V get(K key, Function<? super K, ? extends V> compute) {
    synchronized (kept) {
      V known = kept.get(key);
      if (known != null) {
        return known;
      }
    }
    V value = compute.apply(key);
    synchronized (kept) {
      kept.put(key, value);
    }
    return value;
  }
}
