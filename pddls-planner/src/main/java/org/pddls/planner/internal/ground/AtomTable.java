package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.planner.internal.Deadline;

/**
 * Interns ground atoms {@code [predicate, arg1, ...]} to ids and indexes the atoms marked as indexed by
 * predicate and by (predicate, position, object), for the joins of {@link Matcher}.
 */
final class AtomTable {

  private static final IntList EMPTY = new IntList();

  private static final int EMPTY_SLOT = -1;

  private final Deadline deadline;
  private final List<int[]> atoms = new ArrayList<>();
  /** Per id, the atom's {@link AtomHash}: compared before the arrays, and reused when the table grows. */
  private int[] hashes = new int[1024];
  /** Open addressing with linear probing: atom ids by hash, {@link #EMPTY_SLOT} where free; at most half full. */
  private int[] slots = emptySlots(2048);
  private final List<IntList> byPredicate = new ArrayList<>();
  private final Map<Long, IntList> byArgument = new HashMap<>();
  private final java.util.BitSet indexed = new java.util.BitSet();

  /** Every new atom is a step of grounding: the deadline is checked there. */
  AtomTable(Deadline deadline) {
    this.deadline = deadline;
  }

  /**
   * The atom's id, a new one if it was not there (compare {@link #size()} before and after).
   *
   * @throws Deadline.Exceeded when the deadline has passed
   */
  int intern(int[] atom) {
    deadline.check();
    int hash = AtomHash.of(atom);
    int slot = slotOf(atom, hash);
    if (slots[slot] != EMPTY_SLOT) {
      return slots[slot];
    }
    int id = atoms.size();
    atoms.add(atom);
    if (id == hashes.length) {
      hashes = Arrays.copyOf(hashes, id * 2);
    }
    hashes[id] = hash;
    slots[slot] = id;
    if (2 * atoms.size() > slots.length) {
      rehash();
    }
    return id;
  }

  /** The deadline of the grounding this table belongs to. */
  Deadline deadline() {
    return deadline;
  }

  int find(int[] atom) {
    return slots[slotOf(atom, AtomHash.of(atom))];
  }

  /** The slot holding the atom, or the free slot where it would go. */
  private int slotOf(int[] atom, int hash) {
    int mask = slots.length - 1;
    int slot = hash & mask;
    while (true) {
      int id = slots[slot];
      if (id == EMPTY_SLOT || (hashes[id] == hash && Arrays.equals(atoms.get(id), atom))) {
        return slot;
      }
      slot = (slot + 1) & mask;
    }
  }

  private void rehash() {
    slots = emptySlots(slots.length * 2);
    int mask = slots.length - 1;
    for (int id = 0; id < atoms.size(); id++) {
      int slot = hashes[id] & mask;
      while (slots[slot] != EMPTY_SLOT) {
        slot = (slot + 1) & mask;
      }
      slots[slot] = id;
    }
  }

  private static int[] emptySlots(int size) {
    int[] table = new int[size];
    Arrays.fill(table, EMPTY_SLOT);
    return table;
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
