package org.pddls.planner.validate.internal;

import java.util.Arrays;

/** The object ids of a ground atom's or fluent's arguments; a hash-set key, so never mutated. */
final class Tuple {
  static final Tuple EMPTY = new Tuple(new int[0]);

  private final int[] ids;
  private final int hash;

  Tuple(int[] ids) {
    this.ids = ids;
    this.hash = Arrays.hashCode(ids);
  }

  int size() {
    return ids.length;
  }

  int get(int position) {
    return ids[position];
  }

  @Override
  public boolean equals(Object other) {
    return other instanceof Tuple tuple && tuple.hash == hash && Arrays.equals(tuple.ids, ids);
  }

  @Override
  public int hashCode() {
    return hash;
  }
}
