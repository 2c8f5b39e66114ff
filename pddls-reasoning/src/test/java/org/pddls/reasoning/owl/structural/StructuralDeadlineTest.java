package org.pddls.reasoning.owl.structural;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.time.Duration;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.owl.OwlReasoner;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.pddls.reasoning.owl.ReasoningTimeoutException;

/**
 * The structural closure is bounded as HermiT's tasks are: a chain through owl:topObjectProperty over a
 * thousand individuals asks for a million edges, and a short timeout ends it with the reasoning timeout.
 */
class StructuralDeadlineTest {

  @Test
  void aClosureThatOutgrowsItsTimeoutEndsWithTheReasoningTimeout() {
    StringBuilder ttl = new StringBuilder(BothPaths.TURTLE_PREFIXES).append("""
        ex:is a owl:ObjectProperty . ex:near a owl:ObjectProperty .
        ex:Thing owl:equivalentClass [ a owl:Restriction ; owl:onProperty ex:is ; owl:hasSelf true ] .
        ex:near owl:propertyChainAxiom ( ex:is owl:topObjectProperty ex:is ) .
        """);
    for (int i = 0; i < 1000; i++) {
      ttl.append("ex:i").append(i).append(" a ex:Thing .\n");
    }
    KnowledgeBase kb = KnowledgeBase.builder().add("big.ttl", ttl.toString(), KnowledgeFormat.TURTLE, null)
        .build(ErrorHandler.silent());
    ReasonerSettings settings = ReasonerSettings.builder().timeout(Duration.ofMillis(50)).build();
    ReasoningTimeoutException e =
        assertThrows(ReasoningTimeoutException.class, () -> OwlReasoner.create(settings).prepare(kb));
    assertEquals("reasoning-timeout", e.diagnostics().get(0).code(), e::getMessage);
  }
}
