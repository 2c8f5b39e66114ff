package org.pddls.core.parser;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.Severity;
import org.pddls.core.diag.SyntaxException;

/**
 * One line per bad input in parser/negative/manifest.tsv: the file, where its first error is, and its code
 * or a fragment of its message.
 */
class NegativeParseTest {

  private static final String FOLDER = "/parser/negative/";

  static Stream<Arguments> manifest() throws IOException {
    try (InputStream in = NegativeParseTest.class.getResourceAsStream(FOLDER + "manifest.tsv")) {
      List<String> lines = new String(in.readAllBytes(), StandardCharsets.UTF_8).lines().toList();
      return lines.stream()
          .filter(l -> !l.isBlank() && !l.startsWith("#"))
          .map(l -> l.split("\t"))
          .map(f -> Arguments.of(f[0], f[1], f[2]))
          .toList()
          .stream();
    }
  }

  @ParameterizedTest(name = "{0} -> {1} {2}")
  @MethodSource("manifest")
  void reportsTheFirstErrorWhereExpected(String file, String position, String fragment) throws Exception {
    SyntaxException e =
        assertThrows(SyntaxException.class, () -> PddlParser.create().parse(resource(file), d -> {}));
    Diagnostic first = e.errors().get(0);
    assertEquals(position, first.span().line() + ":" + first.span().column(), first.format());
    assertTrue(
        first.code().equals(fragment) || first.message().contains(fragment) || first.hint().contains(fragment),
        () -> "expected '" + fragment + "' in " + first.format());
    assertTrue(first.span().file().endsWith(file), first.format());
    assertFalse(first.message().contains("expecting {"), "raw ANTLR message: " + first.format());
  }

  @ParameterizedTest
  @MethodSource("manifest")
  void reportsEveryErrorReadablyAndThrowsOnce(String file, String position, String fragment) throws Exception {
    SyntaxException e =
        assertThrows(SyntaxException.class, () -> PddlParser.create().parse(resource(file), d -> {}));
    for (Diagnostic d : e.errors()) {
      assertEquals(Severity.ERROR, d.severity(), d.format());
      assertFalse(d.hint().isEmpty(), "no hint: " + d.format());
      assertFalse(d.message().contains("extraneous input") || d.message().contains("no viable"), d.format());
    }
  }

  static Path resource(String file) throws URISyntaxException {
    return Path.of(NegativeParseTest.class.getResource(FOLDER + file).toURI());
  }
}
