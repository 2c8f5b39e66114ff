package org.pddls.reasoning.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.reasoning.cp.PredicateSignature;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.pipeline.internal.AssertedGraph;
import org.pddls.reasoning.pipeline.internal.Materializers;
import org.pddls.reasoning.pipeline.internal.ReasoningPipeline;

/**
 * A diagnostic about a rule of a conditional predicate is placed where the rule is written: its file, and the
 * line and column of the statement's object; an error inside a SPARQL rule at its own line and column in
 * the file.
 */
class RulePlacesTest {

  private static final String PREFIXES = "@prefix pddls: <uri:pddls#> .\n@prefix ex: <urn:ex:> .\n";

  private static List<Diagnostic> run(Path... files) {
    KnowledgeBase.Builder kb = KnowledgeBase.builder();
    for (Path f : files) {
      kb.add(f);
    }
    List<Diagnostic> seen = new ArrayList<>();
    try {
      ReasoningPipeline.create(Materializers.none()).run(AssertedGraph.of(kb.build(ErrorHandler.silent())),
          List.of(PredicateSignature.of("urn:ex:p", 2)), seen::add);
    } catch (InputException e) {
      // reported to the handler too
    }
    return seen;
  }

  private static Diagnostic only(List<Diagnostic> seen, String code) {
    List<Diagnostic> found = seen.stream().filter(d -> d.code().equals(code)).toList();
    assertEquals(1, found.size(), seen::toString);
    return found.get(0);
  }

  /** The one diagnostic {@code code} of knowledge {@code text} (in rules.ttl) is at {@code rules.ttl:place}. */
  private static void assertPlaced(Path dir, String text, String code, String place) throws Exception {
    Path rules = Files.writeString(dir.resolve("rules.ttl"), text);
    Diagnostic d = only(run(rules), code);
    assertEquals(rules + ":" + place, d.span().label(), d::format);
  }

  @Test
  void aSyntaxErrorInALongLiteralIsAtItsLineAndColumnInTheFile(@TempDir Path dir) throws Exception {
    assertPlaced(dir, PREFIXES
        + "ex:p pddls:establishedWith \"\"\"SELECT ?a ?b\n"
        + "\tWHERE { ?a <urn:ex:q> ?b ((( }\"\"\"@sparql .\n",
        "cp-sparql-syntax", "4:" + (21 + "<urn:ex:q>".length() - "ex:q".length()));
  }

  @Test
  void aSyntaxErrorOnTheLiteralsFirstLineCountsFromTheQuotes(@TempDir Path dir) throws Exception {
    assertPlaced(dir, PREFIXES
        + "ex:p   pddls:establishedWith 'SELECT ?a ?b WHERE { ?a <urn:ex:q> ?b ((( }'@sparql .\n",
        "cp-sparql-syntax", "3:" + (31 + "SELECT ?a ?b WHERE { ?a <urn:ex:q> ?b ".length()));
  }

  /** Past an escape the document's characters are not the query's: the error is at the literal. */
  @Test
  void pastAnEscapeTheErrorIsAtTheLiteral(@TempDir Path dir) throws Exception {
    assertPlaced(dir, PREFIXES
        + "ex:p pddls:establishedWith \"SELECT ?a ?b\\nWHERE { ?a <urn:ex:q> ?b ((( }\"@sparql .\n",
        "cp-sparql-syntax", "3:28");
  }

  @Test
  void aRefusedJavaCallIsWhereTheQueryWritesIt(@TempDir Path dir) throws Exception {
    assertPlaced(dir, PREFIXES
        + "ex:p pddls:establishedWith \"\"\"\nSELECT ?a ?b WHERE {\n  ?a <urn:ex:q> ?b\n"
        + "  FILTER (<java:org.example.Evil>(?a)) }\"\"\"@sparql .\n", "cp-java-refused", "6:11");
  }

  @Test
  void aMissingShapeIsAtTheStatementsObject(@TempDir Path dir) throws Exception {
    assertPlaced(dir, PREFIXES + "\nex:p\n  pddls:establishedWith ex:NoSuchShape .\n", "cp-missing-shape", "5:25");
  }

  /** A file written with lone CRs: the line is counted as the PDDLS parser counts it. */
  @Test
  void loneCarriageReturnsEndLines(@TempDir Path dir) throws Exception {
    assertPlaced(dir, (PREFIXES + "\nex:p\n  pddls:establishedWith ex:NoSuchShape .\n")
        .replace('\n', '\r'), "cp-missing-shape", "5:25");
  }
}
