package org.pddls.core.write;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.SyntaxException;
import org.pddls.core.model.And;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Formula;
import org.pddls.core.model.Or;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.ParserSettings;
import org.pddls.core.parser.PddlParser;

/**
 * The writer's contract on the snippets of {@code write/roundtrip} (together every construct of the
 * model): what it writes parses back to an equal model, and writing that again gives the same text.
 */
class RoundTripTest {

  private static final PddlParser PARSER = PddlParser.create();
  private static final PddlWriter PDDLS = PddlWriter.create(WriterSettings.PDDLS);
  private static final PddlWriter PLAIN = PddlWriter.create(WriterSettings.PLAIN_PDDL);

  static Stream<Path> snippets() throws IOException, URISyntaxException {
    Path dir = Path.of(RoundTripTest.class.getResource("/write/roundtrip").toURI());
    return Files.list(dir).sorted();
  }

  @ParameterizedTest
  @MethodSource("snippets")
  void writtenTextParsesToAnEqualModel(Path snippet) {
    PddlDocument model = PARSER.parse(snippet, ErrorHandler.silent());
    String written = PDDLS.write(model);
    PddlDocument reparsed = PARSER.parse(written, "written " + snippet.getFileName(), ErrorHandler.silent());
    assertEquals(model, reparsed, written);
    assertEquals(written, PDDLS.write(reparsed), "not a fixpoint");
  }

  @ParameterizedTest
  @MethodSource("snippets")
  void plainPddlIsTheModelWithoutItsLinkedData(Path snippet) {
    PddlDocument model = PARSER.parse(snippet, ErrorHandler.silent());
    String written = PLAIN.write(model);
    PddlDocument reparsed = PARSER.parse(written, "plain " + snippet.getFileName(), ErrorHandler.silent());
    assertNull(reparsed.context());
    assertFalse(reparsed.requirements().stream().anyMatch(r -> r.toLowerCase(Locale.ROOT).equals(":semantics")));
    assertEquals(withoutLinkedData(model), reparsed, written);
  }

  @Test
  void deeplyNestedFormulasRoundTrip() {
    Formula f = Atom.of("p", "a");
    for (int depth = 0; depth < 400; depth++) {
      List<Formula> operands = List.of(Atom.of("q" + depth), f);
      f = depth % 2 == 0 ? new And(operands, SourceSpan.NONE) : new Or(operands, SourceSpan.NONE);
    }
    Problem model = Problem.builder("deep", "d").goal(f).build();
    String written = PDDLS.write(model);
    assertEquals(model, PARSER.parse(written, "deep", ErrorHandler.silent()));
  }

  @Test
  void everyDepthTheParserAcceptsIsWritten() {
    int deepest = ParserSettings.builder().build().maxNestingDepth() - 3; // define, :goal and the innermost atom
    String goal = "(and (q) (not ".repeat(deepest / 2) + "(p)" + "))".repeat(deepest / 2);
    String text = "(define (problem deep) (:domain d) (:goal " + goal + "))";
    PddlDocument model = PARSER.parse(text, "deep", ErrorHandler.silent());
    String written = PDDLS.write(model);
    PddlDocument reparsed = PARSER.parse(written, "deep", ErrorHandler.silent());
    assertEquals(model, reparsed);
    assertEquals(model.hashCode(), reparsed.hashCode());
    assertEquals(goal, PddlWriter.formula(((Problem) model).goal()));
  }

  @Test
  void oneLevelDeeperIsRefusedWhereItStarts() {
    int tooDeep = ParserSettings.builder().build().maxNestingDepth() - 1;
    String text = "(define (problem deep) (:domain d) (:goal " + "(not ".repeat(tooDeep) + "(p)" + ")".repeat(tooDeep) + "))";
    SyntaxException e = assertThrows(SyntaxException.class, () -> PARSER.parse(text, "deep", ErrorHandler.silent()));
    assertEquals("too-deep", e.errors().get(0).code());
    assertEquals(1, e.errors().get(0).span().line());
  }

  private static PddlDocument withoutLinkedData(PddlDocument document) {
    List<String> requirements =
        document.requirements().stream()
            .filter(r -> !r.toLowerCase(Locale.ROOT).equals(":semantics"))
            .toList();
    if (document instanceof Domain d) {
      return d.toBuilder().context(null).requirements(requirements).build();
    }
    return ((Problem) document).toBuilder().context(null).requirements(requirements).build();
  }
}
