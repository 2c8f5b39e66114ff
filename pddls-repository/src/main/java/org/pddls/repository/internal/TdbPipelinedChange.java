package org.pddls.repository.internal;

import java.util.List;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import org.apache.jena.query.TxnType;
import org.apache.jena.sparql.core.DatasetGraph;
import org.apache.jena.sparql.core.Quad;
import org.apache.jena.sparql.exec.UpdateExec;
import org.apache.jena.update.UpdateRequest;
import org.pddls.repository.RepositoryException;

/**
 * A change to an embedded TDB2 dataset as one write transaction held by a writer thread of its own, fed
 * through a bounded queue: the caller reads, checks and converts the next file while the store inserts the
 * last one (on a second core), and holds only the pieces in the queue, not the whole change. TDB2 binds a
 * transaction to its thread, so every step of it (begin, the pieces' deletions and insertions in the order
 * given, commit or abort) runs on that one thread; the result is what one transaction applying the pieces in
 * that order gives, whatever the timing. A failure in the writer aborts the transaction at once; the writer
 * then keeps taking (and dropping) pieces until the end, so the caller never blocks on a full queue, and
 * {@link #write} or {@link #commit} rethrows the failure.
 */
final class TdbPipelinedChange implements ChangeWriter {

  /** Pieces waiting for the writer: a domain each, so a few dozen are a few megabytes. */
  private static final int CAPACITY = 32;

  private static final Object COMMIT = new Object();
  private static final Object ABORT = new Object();

  private final String location;
  private final DatasetGraph dataset;
  private final BlockingQueue<Object> queue = new ArrayBlockingQueue<>(CAPACITY);
  private final Thread writer;
  private volatile Throwable failure;
  private boolean written;
  private boolean ended;

  TdbPipelinedChange(String location, DatasetGraph dataset) {
    this.location = location;
    this.dataset = dataset;
    this.writer = new Thread(this::run, "pddls-repository-writer");
    writer.setDaemon(true);
    writer.start();
  }

  @Override
  public void write(ContentWrites piece) {
    if (ended) {
      throw new IllegalStateException("the change has ended");
    }
    rethrowFailure();
    put(piece);
    written = true;
  }

  @Override
  public void commit() {
    if (ended) {
      throw new IllegalStateException("the change has ended");
    }
    end(written ? COMMIT : ABORT);
    rethrowFailure();
  }

  @Override
  public void close() {
    if (!ended) {
      end(ABORT);
    }
  }

  private void end(Object how) {
    ended = true;
    put(how);
    try {
      writer.join();
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      throw new RepositoryException(location, "repo-interrupted", "interrupted", "");
    }
  }

  private void put(Object message) {
    try {
      queue.put(message);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      throw new RepositoryException(location, "repo-interrupted", "interrupted", "");
    }
  }

  private void rethrowFailure() {
    Throwable t = failure;
    if (t instanceof RuntimeException r) {
      throw r;
    }
    if (t instanceof Error e) {
      throw e;
    }
    if (t != null) {
      throw new IllegalStateException(t);
    }
  }

  private void run() {
    boolean inTransaction = false;
    boolean committed = false;
    Object message = null;
    try {
      dataset.begin(TxnType.WRITE);
      inTransaction = true;
      while (true) {
        message = takeQuietly();
        if (message == ABORT) {
          break;
        }
        if (message == COMMIT) {
          // An empty change writes just what every change ends with: the old stamp out, a new one in.
          ContentWrites stampOnly = new ContentWrites();
          apply(stampOnly.deletes(), stampOnly.inserts());
          dataset.commit();
          committed = true;
          break;
        }
        ContentWrites piece = (ContentWrites) message;
        apply(piece.ownDeletes(), piece.ownInserts());
      }
    } catch (Throwable t) {
      failure = t;
      // Dropped until the end message, so that the caller's puts never wait on a writer that has stopped.
      while (message != COMMIT && message != ABORT) {
        message = takeQuietly();
      }
    } finally {
      if (inTransaction) {
        if (!committed) {
          dataset.abort();
        }
        dataset.end();
      }
    }
  }

  private void apply(UpdateRequest deletes, List<Quad> inserts) {
    if (!deletes.getOperations().isEmpty()) {
      UpdateExec.dataset(dataset).update(deletes).execute();
    }
    for (Quad q : inserts) {
      dataset.add(q);
    }
  }

  private Object takeQuietly() {
    while (true) {
      try {
        return queue.take();
      } catch (InterruptedException e) {
        // The caller always sends an end message; keep waiting for it.
      }
    }
  }
}
