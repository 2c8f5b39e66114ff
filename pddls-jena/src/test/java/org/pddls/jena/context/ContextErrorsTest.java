package org.pddls.jena.context;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.net.URISyntaxException;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.Severity;

/** One line per kind of bad context: the code reported and the line and column it is reported at. */
class ContextErrorsTest {

  static Stream<Arguments> badContexts() {
    return Stream.of(
        row("undefined-prefix", 2, 12, "item", "kx:Item"),
        row("undefined-prefix", 4, 9, "k", "uri:k", "item", "k:Item", "x", "zz:y"),
        row("invalid-iri", 2, 9, "a", "http://x.org/a b"),
        row("invalid-iri", 2, 9, "a", "http://x.org/{a}"),
        row("relative-iri", 2, 9, "a", "foo/bar"),
        row("conflicting-term", 3, 5, "a", "urn:a1", "a", "urn:a2"),
        row("context-keyword", 2, 5, "@protected", "true"),
        row("context-cycle", 2, 5, "<", "https://example.org/contexts/cycle-a.jsonld"),
        row("context-unavailable", 2, 5, "<", "https://example.org/contexts/missing.jsonld"),
        row("context-unavailable", 2, 5, "<", "http://example.org/contexts/kitchen-http.jsonld"),
        row("context-unavailable", 2, 5, "<", "file:///etc/passwd"),
        row("relative-context-reference", 2, 5, "<", "kitchen.jsonld"));
  }

  private static Arguments row(String code, int line, int column, String... pairs) {
    return Arguments.of(code, line, column, List.of(pairs));
  }

  @ParameterizedTest(name = "{0} at {1}:{2} for {3}")
  @MethodSource("badContexts")
  void reportsAtTheMappingThenThrows(String code, int line, int column, List<String> pairs)
      throws URISyntaxException {
    ContextResolver resolver =
        ContextResolver.create(ContextSettings.builder().catalog(ContextResolverTest.catalog()).build());
    String file = code.equals("relative-context-reference") ? "" : "t.pddls";
    DiagnosticCollector seen = new DiagnosticCollector(null);
    ContextException e =
        assertThrows(
            ContextException.class,
            () ->
                resolver.resolve(
                    Fixtures.demoDomain(Fixtures.contextIn(file, pairs.toArray(String[]::new))), seen));
    Diagnostic first = e.errors().get(0);
    assertEquals(code, first.code(), e.getMessage());
    assertEquals(Severity.ERROR, first.severity());
    assertEquals(line, first.span().line(), e.getMessage());
    assertEquals(column, first.span().column(), e.getMessage());
    assertFalse(first.hint().isEmpty() && !code.startsWith("context-unavailable"), "a hint: " + first);
    assertEquals(e.diagnostics(), seen.diagnostics(), "everything went through the handler");
  }
}
