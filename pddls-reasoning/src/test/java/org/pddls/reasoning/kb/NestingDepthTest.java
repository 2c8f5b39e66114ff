package org.pddls.reasoning.kb;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.core.diag.ErrorHandler;

/**
 * Knowledge nested 50,000 deep would overflow the parsers' stacks: every syntax is refused at the first
 * bracket beyond 1,000 levels, with its position, and ordinary nesting still reads.
 */
class NestingDepthTest {

  private static final int DEEP = 50_000;

  @ParameterizedTest(name = "{0} {1}...{2}")
  @CsvSource(delimiter = '|', textBlock = """
      TURTLE         | @prefix ex: <http://e.org/> .\\nex:a ex:p     | [ ex:p       | ] .
      TURTLE         | @prefix ex: <http://e.org/> .\\nex:a ex:p     | (            | ) .
      JSON_LD        | {"@id": "http://e.org/a",\\n"http://e.org/p": | {"http://e.org/p": | }}
      JSON_LD        | {"@id": "http://e.org/a",\\n"http://e.org/p": | [            | ]}
      OWL_FUNCTIONAL | Prefix(ex:=<http://e.org/>)\\nOntology(SubClassOf(ex:A | ObjectIntersectionOf(ex:B | ))
      RDF_XML        | <rdf:RDF xmlns:rdf='http://www.w3.org/1999/02/22-rdf-syntax-ns#' xmlns:ex='http://e.org/'>\\n<rdf:Description rdf:about='http://e.org/a'> | <ex:p rdf:parseType='Resource'> | </rdf:Description></rdf:RDF>
      """)
  void deepNestingIsRefusedAtItsPosition(KnowledgeFormat format, String head, String open, String tail) {
    String text = head.replace("\\n", "\n") + " " + (open + " ").repeat(DEEP) + tail;
    String name = "deep." + format.extensions().get(0);
    KnowledgeException e = assertThrows(KnowledgeException.class,
        () -> KnowledgeBase.builder().add(name, text, format, null).build(ErrorHandler.silent()));
    assertEquals("kb-too-deep", e.errors().get(0).code(), e::getMessage);
    assertEquals(name, e.file());
    assertEquals(2, e.line(), e::getMessage);
    assertTrue(e.getMessage().contains("1000 levels"), e::getMessage);
  }

  /** Within the limit, class expressions nested 990 deep read and reason (the OWL API recurses on them). */
  @Test
  void deepClassExpressionsWithinTheLimitReadAndReason() {
    String text = "Prefix(ex:=<http://e.org/>)\nOntology(SubClassOf(ex:A "
        + "ObjectIntersectionOf(ex:B ".repeat(990) + "ex:C" + ")".repeat(990) + "))\n";
    KnowledgeBase kb = KnowledgeBase.builder().add("deep-ok.ofn", text, KnowledgeFormat.OWL_FUNCTIONAL, null)
        .build(ErrorHandler.silent());
    org.pddls.reasoning.owl.OwlReasoner.create().prepare(kb);
    assertTrue(kb.graph().size() > 990);
  }

  @Test
  void nestingWithinTheLimitAndBracketsInStringsAndIrisRead() {
    String text = "@prefix ex: <http://e.org/> .\n"
        + "ex:a ex:p " + "[ ex:p ".repeat(50) + "ex:b" + " ]".repeat(50) + " .\n"
        + "ex:a ex:label \"" + "[(".repeat(5000) + "\" .\n"
        + "ex:a ex:list (" + " ex:x".repeat(5000) + " ) .\n";
    KnowledgeBase kb = KnowledgeBase.builder().add("ok.ttl", text, KnowledgeFormat.TURTLE, null)
        .build(ErrorHandler.silent());
    assertTrue(kb.graph().size() > 5000);
  }
}
