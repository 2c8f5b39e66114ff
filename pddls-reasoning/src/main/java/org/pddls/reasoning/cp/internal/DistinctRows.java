package org.pddls.reasoning.cp.internal;

import java.util.HashSet;
import java.util.List;
import java.util.Objects;
import java.util.Set;
import org.apache.jena.graph.Node;

/**
 * The DISTINCT of a SELECT rule, done here instead of by ARQ. ARQ keeps the rows seen in a hash set keyed by
 * its bindings, whose hash code combines the nodes' hash codes without mixing: for sequentially numbered IRIs
 * (Pillar_i, Hole_j) few distinct values come out, the set's buckets turn into trees, and at the scaled pegs
 * and holes (N = 1000, 177,665 rows) a quarter of the rule's time went into those lookups. Here each node's
 * hash is mixed first. Same rows in the same order (first occurrence), since DISTINCT keeps the first one.
 */
final class DistinctRows {

  private final Set<Key> seen = new HashSet<>();

  /** True the first time these arguments (unbound ones as null) are seen. */
  boolean firstTime(List<Node> row) {
    return seen.add(new Key(row));
  }

  private static final class Key {
    private final List<Node> row;
    private final int hash;

    Key(List<Node> row) {
      this.row = row;
      int h = 1;
      for (Node n : row) {
        h = 31 * h + mix(Objects.hashCode(n));
      }
      this.hash = h;
    }

    private static int mix(int h) {
      h *= 0x9E3779B9;
      return h ^ (h >>> 15);
    }

    @Override
    public boolean equals(Object o) {
      return o instanceof Key k && hash == k.hash && row.equals(k.row);
    }

    @Override
    public int hashCode() {
      return hash;
    }
  }
}
