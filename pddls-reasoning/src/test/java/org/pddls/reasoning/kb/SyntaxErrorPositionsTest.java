package org.pddls.reasoning.kb;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.core.diag.ErrorHandler;

/** One line per format: the text ({@code \n} for line breaks), then the line and column of the error. */
class SyntaxErrorPositionsTest {

  @ParameterizedTest(name = "{0}: {2}:{3}")
  @CsvSource(
      delimiter = '|',
      value = {
        "TURTLE|@prefix ex: <http://e.org/> .\\nex:a ex:p ex:b .\\nex:c ex:p ;; .|3|11",
        "N_TRIPLES|<http://e.org/a> <http://e.org/p> <http://e.org/b> .\\n<http://e.org/a> <http://e.org/p> .|2|35",
        "RDF_XML|<rdf:RDF xmlns:rdf='http://www.w3.org/1999/02/22-rdf-syntax-ns#'>\\n  <rdf:Description>\\n</rdf:RDF>|3|3",
        "JSON_LD|{\\n  \"@id\": \"http://e.org/a\",\\n  \"http://e.org/p\": \\n}|4|1",
        "OWL_FUNCTIONAL|Prefix(ex:=<http://e.org/>)\\nOntology(\\n  ClassAssertion(ex:C ex:a\\n  SubClassOf(ex:C)\\n)|4|5",
        "MANCHESTER|Prefix: ex: <http://e.org/>\\nOntology: <http://e.org/o>\\nClass: ex:C\\n    SubClassOf: and and\\n|4|17",
        "MANCHESTER|Prefix: ex: <http://e.org/>\\nClass: ex:C\\n  SubClassOf: and|3|15",
        "OWL_XML|<?xml version='1.0'?>\\n<Ontology xmlns='http://www.w3.org/2002/07/owl#'>\\n  <Declaration><Class IRI='http://e.org/C'></Declaration>\\n</Ontology>|3|46",
      })
  void errorNamesFileLineAndColumn(KnowledgeFormat format, String text, int line, int column) {
    KnowledgeBase.Builder b = KnowledgeBase.builder().add("bad." + format.extensions().get(0), text.replace("\\n", "\n"), format, null);
    KnowledgeException e = assertThrows(KnowledgeException.class, () -> b.build(ErrorHandler.silent()));
    assertEquals("bad." + format.extensions().get(0), e.file(), e::getMessage);
    assertEquals(line + ":" + column, e.line() + ":" + e.column(), e::getMessage);
  }

  /** The same positions when the lines end with lone CRs, or with CR, CRLF and LF mixed. */
  @ParameterizedTest(name = "{0} with lone CRs: {2}:{3}")
  @CsvSource(
      delimiter = '|',
      value = {
        "TURTLE|@prefix ex: <http://e.org/> .\\nex:a ex:p ex:b .\\nex:c ex:p ;; .|3|11",
        "N_TRIPLES|<http://e.org/a> <http://e.org/p> <http://e.org/b> .\\n<http://e.org/a> <http://e.org/p> .|2|35",
        "RDF_XML|<rdf:RDF xmlns:rdf='http://www.w3.org/1999/02/22-rdf-syntax-ns#'>\\n  <rdf:Description>\\n</rdf:RDF>|3|3",
        "JSON_LD|{\\n  \"@id\": \"http://e.org/a\",\\n  \"http://e.org/p\": \\n}|4|1",
        "OWL_FUNCTIONAL|Prefix(ex:=<http://e.org/>)\\nOntology(\\n  ClassAssertion(ex:C ex:a\\n  SubClassOf(ex:C)\\n)|4|5",
        "MANCHESTER|Prefix: ex: <http://e.org/>\\nOntology: <http://e.org/o>\\nClass: ex:C\\n    SubClassOf: and and\\n|4|17",
        "MANCHESTER|Prefix: ex: <http://e.org/>\\nClass: ex:C\\n  SubClassOf: and|3|15",
        "OWL_XML|<?xml version='1.0'?>\\n<Ontology xmlns='http://www.w3.org/2002/07/owl#'>\\n  <Declaration><Class IRI='http://e.org/C'></Declaration>\\n</Ontology>|3|46",
      })
  void positionsCountLoneCrsAsLineEnds(KnowledgeFormat format, String text, int line, int column) {
    String[] ends = {"\r", "\r\n", "\n"};
    for (boolean mixed : new boolean[] {false, true}) {
      String[] parts = text.split("\\\\n", -1);
      StringBuilder sb = new StringBuilder(parts[0]);
      for (int i = 1; i < parts.length; i++) {
        sb.append(mixed ? ends[i % 3] : "\r").append(parts[i]);
      }
      KnowledgeBase.Builder b = KnowledgeBase.builder().add("bad." + format.extensions().get(0), sb.toString(), format, null);
      KnowledgeException e = assertThrows(KnowledgeException.class, () -> b.build(ErrorHandler.silent()));
      // The line everywhere; the column too where the parser counts it by characters (RIOT's text syntaxes).
      boolean exactColumn = format == KnowledgeFormat.TURTLE || format == KnowledgeFormat.N_TRIPLES
          || format == KnowledgeFormat.JSON_LD;
      assertEquals(exactColumn ? line + ":" + column : String.valueOf(line),
          exactColumn ? e.line() + ":" + e.column() : String.valueOf(e.line()),
          (mixed ? "mixed: " : "lone CRs: ") + e.getMessage());
    }
  }
}
