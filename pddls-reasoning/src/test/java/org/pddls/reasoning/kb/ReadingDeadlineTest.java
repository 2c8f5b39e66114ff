package org.pddls.reasoning.kb;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.time.Duration;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.Deadline;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.owl.ReasoningTimeoutException;

/** Reading knowledge honours the run's deadline: the parser stops between buffers, a timeout error. */
class ReadingDeadlineTest {

  @Test
  void aLargeDocumentStopsAtTheDeadline() {
    StringBuilder ttl = new StringBuilder("@prefix ex: <http://e.org/> .\n");
    for (int i = 0; i < 400_000; i++) {
      ttl.append("ex:s").append(i).append(" ex:p ex:o").append(i).append(" ; ex:q \"v").append(i).append("\" .\n");
    }
    KnowledgeBase.Builder b = KnowledgeBase.builder().deadline(Deadline.after(Duration.ofMillis(50)))
        .add("large.ttl", ttl.toString(), KnowledgeFormat.TURTLE, null);
    ReasoningTimeoutException e = assertThrows(ReasoningTimeoutException.class, () -> b.build(ErrorHandler.silent()));
    assertEquals("reasoning-timeout", e.diagnostics().get(0).code());
  }

  @Test
  void withoutADeadlineTheSameDocumentReads() {
    KnowledgeBase kb = KnowledgeBase.builder()
        .add("small.ttl", "@prefix ex: <http://e.org/> . ex:a ex:p ex:b .", KnowledgeFormat.TURTLE, null)
        .build(ErrorHandler.silent());
    assertEquals(1, kb.graph().size());
  }
}
