package org.pddls.planner.internal.ground;

/**
 * The hash of a structured atom or term {@code [symbol, arg1, ...]}: every element mixed in with
 * MurmurHash3's 32-bit steps and the result finalized. {@code Arrays.hashCode}'s 31·h + x collides on
 * exactly the shape ground atoms have, small ids in few positions ({@code (on a b)} and
 * {@code (on a+1 b-31)} agree), so hundreds of thousands of atoms fell into a few thousand values.
 */
final class AtomHash {

  private AtomHash() {}

  static int of(int[] elements) {
    int h = elements.length;
    for (int x : elements) {
      int k = x * 0xcc9e2d51;
      k = Integer.rotateLeft(k, 15) * 0x1b873593;
      h ^= k;
      h = Integer.rotateLeft(h, 13) * 5 + 0xe6546b64;
    }
    h ^= h >>> 16;
    h *= 0x85ebca6b;
    h ^= h >>> 13;
    h *= 0xc2b2ae35;
    return h ^ (h >>> 16);
  }
}
