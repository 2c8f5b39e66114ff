package org.pddls.core.parser;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.Domain;

/** LF, CRLF and a lone CR each end a line, in positions and in diagnostics. */
class LineEndTest {

  private final PddlParser parser = PddlParser.create();

  private static String domain(String eol) {
    return String.join(eol, "(define (domain d)", "  (:predicates (p ?x))", "  (:action a", "   :effect (p ?y)))");
  }

  @Test
  void aLoneCrEndsALineInSpans() {
    for (String eol : new String[] {"\n", "\r\n", "\r"}) {
      Domain d = (Domain) parser.parse(domain(eol), "d.pddl", x -> {});
      assertEquals(2, d.predicates().get(0).span().line(), "line end " + eol.replace("\r", "CR").replace("\n", "LF"));
      assertEquals(3, d.structures().get(0).span().line());
    }
  }

  @Test
  void aLoneCrEndsALineInSyntaxErrors() {
    for (String eol : new String[] {"\n", "\r\n", "\r"}) {
      String text = String.join(eol, "(define (domain d)", "  (:predicates (p ?x))", "  (:action a", "   :effect (p @)))");
      InputException e = assertThrows(InputException.class, () -> parser.parse(text, "d.pddl", x -> {}));
      Diagnostic first = e.diagnostics().get(0);
      assertEquals(4, first.span().line(), first.toString());
    }
  }

  @Test
  void aLoneCrEndsALineBeforeABadByte(@TempDir Path dir) throws IOException {
    byte[] good = "(define (domain d)\r  (:predicates (p))\r  ".getBytes(StandardCharsets.UTF_8);
    byte[] bytes = java.util.Arrays.copyOf(good, good.length + 2);
    bytes[good.length] = (byte) 0xC3;
    bytes[good.length + 1] = (byte) 0x28;
    Path file = Files.write(dir.resolve("d.pddl"), bytes);
    InputException e = assertThrows(InputException.class, () -> parser.parse(file, x -> {}));
    assertEquals(3, e.diagnostics().get(0).span().line(), e.diagnostics().get(0).toString());
  }
}
