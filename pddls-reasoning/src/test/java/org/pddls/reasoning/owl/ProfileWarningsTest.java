package org.pddls.reasoning.owl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.Diagnostic;
import org.pddls.reasoning.cp.TestKnowledge;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;

/** OWL 2 DL warnings: undeclared use declares, real violations are listed, in the same order every run. */
class ProfileWarningsTest {

  private static List<Diagnostic> warnings(KnowledgeBase kb) {
    List<Diagnostic> seen = new ArrayList<>();
    OwlReasoner.create().prepare(kb, seen::add);
    return seen.stream().filter(d -> d.code().startsWith("owl2-dl")).toList();
  }

  @Test
  void rdfsStyleKnowledgeOfIbmsDemoGivesNoWarning() {
    KnowledgeBase kb = KnowledgeBase.builder()
        .add(TestKnowledge.peer("hole_onto.ttl")).add(TestKnowledge.peer("objects.ttl"))
        .build(org.pddls.core.diag.ErrorHandler.silent());
    assertEquals(List.of(), warnings(kb));
  }

  @Test
  void undeclaredClassesAndPropertiesAreDeclaredByTheirUse() {
    KnowledgeBase kb = KnowledgeBase.builder().add("rdfs.ttl", """
        @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
        @prefix ex: <http://e.org/> .
        ex:Peg rdfs:subClassOf ex:Thing .
        ex:p1 a ex:Peg .
        """, KnowledgeFormat.TURTLE, null).build(org.pddls.core.diag.ErrorHandler.silent());
    assertEquals(List.of(), warnings(kb));
  }

  @Test
  void realViolationsAreListedInAStableOrder() {
    StringBuilder ttl = new StringBuilder("""
        @prefix owl: <http://www.w3.org/2002/07/owl#> .
        @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
        @prefix ex: <http://e.org/> .
        """);
    // Each IRI both an object and a data property (illegal punning): outside OWL 2 DL.
    for (int i = 0; i < 12; i++) {
      ttl.append("ex:p").append(i).append(" a owl:ObjectProperty, owl:DatatypeProperty .\n");
    }
    List<String> first = null;
    for (int run = 0; run < 3; run++) {
      KnowledgeBase kb = KnowledgeBase.builder().add("dl.ttl", ttl.toString(), KnowledgeFormat.TURTLE, null)
          .build(org.pddls.core.diag.ErrorHandler.silent());
      List<String> lines = warnings(kb).stream().map(Diagnostic::format).toList();
      assertTrue(lines.size() > 1, lines::toString);
      assertTrue(lines.get(0).contains("outside OWL 2 DL"), lines::toString);
      if (first == null) {
        first = lines;
      } else {
        assertEquals(first, lines);
      }
    }
    List<String> sorted = first.subList(1, first.size()).stream().sorted().toList();
    assertEquals(sorted, first.subList(1, first.size()));
  }
}
