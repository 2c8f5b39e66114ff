package org.pddls.repository.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicInteger;
import org.apache.jena.graph.Node;
import org.apache.jena.sparql.core.DatasetGraph;
import org.apache.jena.sparql.core.DatasetGraphWrapper;
import org.apache.jena.system.Txn;
import org.apache.jena.tdb2.DatabaseMgr;
import org.apache.jena.tdb2.sys.TDBInternal;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The TDB2 writer thread: one transaction, in order, and a failure in it aborts everything written before. */
class TdbPipelinedChangeTest {

  @TempDir Path work;

  @Test
  void piecesCommittedTogetherAreThereWithOneChangeStamp() {
    DatasetGraph dataset = DatabaseMgr.connectDatasetGraph(work.toString());
    try {
      try (ChangeWriter change = new TdbPipelinedChange(work.toString(), dataset)) {
        for (int i = 0; i < 100; i++) {
          change.write(piece(i));
        }
        change.commit();
      }
      assertEquals(100 * 3 + 1, size(dataset));
      assertEquals(1, Txn.calculateRead(dataset, () -> dataset.stream(RepoVocabulary.CATALOG, Node.ANY,
          RepoVocabulary.CHANGE_STAMP, Node.ANY).count()));
    } finally {
      TDBInternal.expel(dataset);
    }
  }

  @Test
  void aChangeClosedWithoutCommitLeavesNothing() {
    DatasetGraph dataset = DatabaseMgr.connectDatasetGraph(work.toString());
    try {
      try (ChangeWriter change = new TdbPipelinedChange(work.toString(), dataset)) {
        for (int i = 0; i < 50; i++) {
          change.write(piece(i));
        }
      }
      assertEquals(0, size(dataset));
    } finally {
      TDBInternal.expel(dataset);
    }
  }

  @Test
  void aStoreFailureInTheMiddleAbortsWhatWasWrittenAndTheCallerNeverBlocks() {
    DatasetGraph tdb = DatabaseMgr.connectDatasetGraph(work.toString());
    try {
      try (ChangeWriter change = new TdbPipelinedChange(work.toString(), tdb)) {
        change.write(piece(0));
        change.commit();
      }
      AtomicInteger adds = new AtomicInteger();
      DatasetGraph failing = new DatasetGraphWrapper(tdb) {
        @Override
        public void add(org.apache.jena.sparql.core.Quad quad) {
          if (adds.incrementAndGet() == 150) {
            throw new IllegalStateException("disk full");
          }
          super.add(quad);
        }
      };
      ChangeWriter change = new TdbPipelinedChange(work.toString(), failing);
      RuntimeException e = assertThrows(RuntimeException.class, () -> {
        // Far more pieces than the queue holds: once the writer has failed, the caller is told, never stuck.
        for (int i = 1; i < 1000; i++) {
          change.write(piece(i));
        }
        change.commit();
      });
      change.close();
      assertTrue(e.getMessage().contains("disk full"), e::toString);
      assertTrue(adds.get() >= 150);
      assertEquals(3 + 1, size(tdb));
    } finally {
      TDBInternal.expel(tdb);
    }
  }

  private static ContentWrites piece(int i) {
    ContentWrites w = new ContentWrites();
    Node g = RepoVocabulary.domainGraph("sha" + i);
    w.insert(g, g, RepoVocabulary.SHA256, ContentWrites.literal("sha" + i));
    w.insert(g, g, RepoVocabulary.FILE_NAME, ContentWrites.literal("file" + i));
    w.catalog(g, RepoVocabulary.VERSION, ContentWrites.integer(1));
    return w;
  }

  private static long size(DatasetGraph dataset) {
    return Txn.calculateRead(dataset, () -> dataset.stream().count());
  }
}
