package org.pddls.reasoning.kb.internal;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.apache.jena.graph.Triple;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.diag.CallDeadline;
import org.pddls.core.diag.Deadline;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.kb.KnowledgeSource;

/**
 * A triple's place is found by reading its document again, and only where that is cheap and in time: a
 * document larger than the bound, or a call whose deadline has passed, gives the document alone.
 */
class TriplePositionsTest {

  private static final String TEXT = "@prefix ex: <urn:ex:> .\n\nex:a ex:p\n    ex:b .\n";

  private static KnowledgeSource source(Path file) {
    return new KnowledgeSource(file.toString(), file, KnowledgeFormat.TURTLE, "", 1);
  }

  private static boolean wanted(Triple t) {
    return t.getObject().isURI() && t.getObject().getURI().equals("urn:ex:b");
  }

  @Test
  void theObjectsLineAndColumn(@TempDir Path dir) throws Exception {
    Path file = Files.writeString(dir.resolve("k.ttl"), TEXT);
    assertEquals(SourceSpan.at(file.toString(), 4, 5), TriplePositions.locate(source(file), TriplePositionsTest::wanted));
  }

  @Test
  void aPassedDeadlineGivesTheDocumentAlone(@TempDir Path dir) throws Exception {
    Path file = Files.writeString(dir.resolve("k.ttl"), TEXT);
    SourceSpan span = CallDeadline.within(Deadline.after(Duration.ofNanos(1)),
        () -> TriplePositions.locate(source(file), TriplePositionsTest::wanted));
    assertEquals(SourceSpan.at(file.toString(), 0, 0), span);
  }

  @Test
  void aDocumentLargerThanTheBoundIsNotReadAgain(@TempDir Path dir) throws Exception {
    StringBuilder big = new StringBuilder(TEXT);
    String comment = "# " + "x".repeat(1021) + "\n";
    while (big.length() <= TriplePositions.MAX_BYTES) {
      big.append(comment);
    }
    Path file = Files.writeString(dir.resolve("big.ttl"), big);
    assertEquals(SourceSpan.at(file.toString(), 0, 0), TriplePositions.locate(source(file), TriplePositionsTest::wanted));
  }
}
