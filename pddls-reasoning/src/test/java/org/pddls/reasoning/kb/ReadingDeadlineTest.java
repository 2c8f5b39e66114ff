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

  /**
   * The OWL API parses through the deadline, but then writes the ontology's RDF and RIOT reads it back: for a
   * class of 100,000 individuals, many times the parse, seconds on a fast machine. The deadline ends the
   * reading in the timeout error, not after the whole mapping, whether the parse fitted in it (a fast machine)
   * or not.
   */
  @Test
  void anOwlDocumentWhoseMappingToRdfOutlivesTheDeadlineStopsAtIt() {
    StringBuilder ofn = new StringBuilder("Prefix(:=<http://e.org/>)\nOntology(<http://e.org/o>\n");
    ofn.append("EquivalentClasses(:C ObjectOneOf(");
    for (int i = 0; i < 100_000; i++) {
      ofn.append(" :i").append(i);
    }
    ofn.append("))\n)\n");
    KnowledgeBase.Builder b = KnowledgeBase.builder().deadline(Deadline.after(Duration.ofMillis(200)))
        .add("one-of.ofn", ofn.toString(), KnowledgeFormat.OWL_FUNCTIONAL, null);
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
