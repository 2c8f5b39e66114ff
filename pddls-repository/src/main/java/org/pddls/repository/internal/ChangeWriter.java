package org.pddls.repository.internal;

/**
 * One change to the store written piece by piece ({@link Store#beginChange}): nothing of it is visible until
 * {@link #commit}, and {@link #close} without a commit leaves the store as it was. Pieces are applied in the
 * order given, each one's deletions before its insertions; a store may also run every piece's deletions before
 * every insertion (one SPARQL Update request), so pieces must not delete what an earlier piece inserted.
 */
public interface ChangeWriter extends AutoCloseable {

  /** One piece: its deletions, then its insertions (no change stamp: {@link #commit} writes it). */
  void write(ContentWrites piece);

  /** Makes the change visible with a fresh change stamp; nothing written is no change (and no stamp). */
  void commit();

  /** Ends the change: without a commit, nothing of it stays. */
  @Override
  void close();
}
