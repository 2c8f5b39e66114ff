package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Interns ground atoms {@code [predicate, arg1, ...]} to ids and indexes the atoms marked as indexed by
 * predicate and by (predicate, position, object), for the joins of {@link Matcher}.
 */
final class AtomTable {

  private static final IntList EMPTY = new IntList();

  private record Key(int[] atom, int hash) {
    Key(int[] atom) {
      this(atom, Arrays.hashCode(atom));
    }

    @Override
    public boolean equals(Object o) {
      return o instanceof Key k && k.hash == hash && Arrays.equals(k.atom, atom);
    }

    @Override
    public int hashCode() {
      return hash;
    }
  }

  private final Map<Key, Integer> ids = new HashMap<>();
  private final List<int[]> atoms = new ArrayList<>();
  private final List<IntList> byPredicate = new ArrayList<>();
  private final Map<Long, IntList> byArgument = new HashMap<>();
  private final java.util.BitSet indexed = new java.util.BitSet();

  /** The atom's id, a new one if it was not there (compare {@link #size()} before and after). */
  int intern(int[] atom) {
    Key key = new Key(atom);
    Integer id = ids.get(key);
    if (id == null) {
      id = atoms.size();
      ids.put(key, id);
      atoms.add(atom);
    }
    return id;
  }

  int find(int[] atom) {
    Integer id = ids.get(new Key(atom));
    return id == null ? -1 : id;
  }

  int[] atom(int id) {
    return atoms.get(id);
  }

  int size() {
    return atoms.size();
  }

  void index(int id) {
    if (indexed.get(id)) {
      return;
    }
    indexed.set(id);
    int[] atom = atoms.get(id);
    while (byPredicate.size() <= atom[0]) {
      byPredicate.add(new IntList());
    }
    byPredicate.get(atom[0]).add(id);
    for (int pos = 1; pos < atom.length; pos++) {
      byArgument.computeIfAbsent(argumentKey(atom[0], pos, atom[pos]), k -> new IntList()).add(id);
    }
  }

  boolean isIndexed(int id) {
    return indexed.get(id);
  }

  IntList withPredicate(int predicate) {
    return predicate < byPredicate.size() ? byPredicate.get(predicate) : EMPTY;
  }

  IntList withArgument(int predicate, int position, int object) {
    return byArgument.getOrDefault(argumentKey(predicate, position, object), EMPTY);
  }

  private static long argumentKey(int predicate, int position, int object) {
    return ((long) predicate << 40) | ((long) position << 32) | (object & 0xffffffffL);
  }
}
