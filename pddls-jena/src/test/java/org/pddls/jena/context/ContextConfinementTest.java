package org.pddls.jena.context;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.Domain;

/**
 * Remote prefixes are compared as parsed IRIs, not as text; a catalog vouches for the files in its own
 * folder only; a broken catalog is a diagnostic, with nothing printed by the XML parser.
 */
class ContextConfinementTest {

  private static final String CONTEXT = "{\"@context\": {\"available\": \"http://example.org/r/available\"}}";

  @TempDir Path dir;

  @ParameterizedTest(name = "{0} under {1}: {2}")
  @CsvSource({
      "https://host.org/ctx/a.jsonld,          https://host.org/ctx/,       true",
      "https://HOST.org:443/ctx/a.jsonld,      https://host.org/ctx/,       true",
      "https://host.org/ctx,                   https://host.org/ctx,        true",
      "https://host.org/ctx/a.jsonld,          https://host.org/ctx,        true",
      "https://host.org/ctxs/a.jsonld,         https://host.org/ctx,        false",
      "https://host.org@evil.org/ctx/a,        https://host.org,            false",
      "https://user@host.org/ctx/a,            https://host.org/,           false",
      "https://host.org:18766/ctx/a,           https://host.org:1876,       false",
      "https://host.org:1876/ctx/a,            https://host.org:1876,       true",
      "https://host.org/ctx/../secret/a,       https://host.org/ctx/,       false",
      "https://host.org/ctx/%2e%2e/secret/a,   https://host.org/ctx/,       false",
      "https://host.org/ctx/./b/../a.jsonld,   https://host.org/ctx/,       true",
      "https://host.org.evil.org/ctx/a,        https://host.org,            false",
      "http://host.org/ctx/a,                  https://host.org/,           false",
      "https://host.org/ctx/..%2fsecret/a,     https://host.org/ctx/,       false",
      "https://host.org/ctx/%2E%2e%2Fsecret/a, https://host.org/ctx/,       false",
      "https://host.org/ctx/..%5csecret/a,     https://host.org/ctx/,       false",
      "https://host.org/ctx/%252e%252e/a,      https://host.org/ctx/,       false",
      "https://host.org/%63tx/a.jsonld,        https://host.org/ctx/,       true",
      "HTTPS://[::1]:443/ctx/a.jsonld,         https://[::1]/ctx/,          true",
      "https://[::1]:8443/ctx/a.jsonld,        https://[::1]/ctx/,          false",
      "https://host.org./ctx/a.jsonld,         https://host.org/ctx/,       false",
  })
  void remotePrefixesCompareComponents(String iri, String prefix, boolean admitted) {
    assertEquals(admitted, RemotePrefix.parse(prefix).orElseThrow().admits(iri), iri + " under " + prefix);
  }

  @Test
  void prefixesThatAreNoneAreRefused() {
    assertTrue(ContextSettings.remotePrefixProblem("https://user@host.org/").isPresent());
    assertTrue(ContextSettings.remotePrefixProblem("host.org/ctx").isPresent());
    assertTrue(ContextSettings.remotePrefixProblem("http://host.org/").isPresent());
    assertEquals(Optional.empty(), ContextSettings.remotePrefixProblem("https://host.org/ctx/"));
  }

  @Test
  void aCatalogReadsItsOwnFolderWithoutPermission() throws IOException {
    Path catalogFolder = Files.createDirectories(dir.resolve("catalog"));
    Files.writeString(catalogFolder.resolve("inside.jsonld"), CONTEXT);
    Path catalog = catalog(catalogFolder, "<uri name=\"https://example.org/in.jsonld\" uri=\"inside.jsonld\"/>");
    assertTrue(resolves(settings(catalog), "https://example.org/in.jsonld").isEmpty());
  }

  @ParameterizedTest(name = "{0}")
  @CsvSource(delimiterString = "|", value = {
      "a name leading upwards   | <uri name=\"https://example.org/x.jsonld\" uri=\"../secret/x.jsonld\"/>",
      "an absolute file: IRI    | <uri name=\"https://example.org/x.jsonld\" uri=\"FILE_IRI\"/>",
      "a rewrite leading upward | <rewriteURI uriStartString=\"https://example.org/\" rewritePrefix=\"../secret/\"/>",
  })
  void aCatalogTargetOutsideItsFolderNeedsAnAllowedFolder(String what, String entry) throws IOException {
    Path catalogFolder = Files.createDirectories(dir.resolve("catalog"));
    Path secret = Files.createDirectories(dir.resolve("secret"));
    Files.writeString(secret.resolve("x.jsonld"), CONTEXT);
    Path catalog = catalog(catalogFolder, entry.replace("FILE_IRI", secret.resolve("x.jsonld").toUri().toString()));
    List<Diagnostic> refused = resolves(settings(catalog), "https://example.org/x.jsonld");
    assertEquals(1, refused.size(), refused::toString);
    assertTrue(refused.get(0).message().contains("outside the allowed folders"), refused::toString);
    assertTrue(refused.get(0).hint().contains("--allow-folder"), refused::toString);
    ContextSettings allowed = settings(catalog).toBuilder().allowFolder(secret).build();
    assertTrue(resolves(allowed, "https://example.org/x.jsonld").isEmpty(), what);
  }

  @Test
  void aBrokenCatalogPrintsNothingButItsDiagnostic() throws IOException {
    Path catalog = Files.writeString(dir.resolve("catalog-v001.xml"), "<catalog>\n  <uri name=\"x\" <oops/>\n");
    PrintStream saved = System.err;
    ByteArrayOutputStream stderr = new ByteArrayOutputStream();
    System.setErr(new PrintStream(stderr, true, StandardCharsets.UTF_8));
    ContextException e;
    try {
      e = assertThrows(ContextException.class, () -> ContextResolver.create(settings(catalog)));
    } finally {
      System.setErr(saved);
    }
    assertEquals("", stderr.toString(StandardCharsets.UTF_8));
    assertEquals("catalog-unreadable", e.errors().get(0).code());
    assertEquals(2, e.errors().get(0).span().line(), e.errors()::toString);
    assertFalse(e.errors().get(0).message().contains("[Fatal Error]"));
  }

  /** A context document nested some thousands of levels is refused with its position, not a stack overflow. */
  @ParameterizedTest(name = "{0}")
  @CsvSource({"scoped contexts", "arrays"})
  void deeplyNestedContextDocumentsAreRefused(String what) throws IOException {
    Path folder = Files.createDirectories(dir.resolve("deep"));
    int n = 20_000;
    String body = what.equals("arrays")
        ? "{\"@context\": {\"available\": \"http://example.org/r/available\", \"x\": " + "[".repeat(n) + "]".repeat(n) + "}}"
        : "{\"@context\": " + "{\"t\": {\"@id\": \"http://e/t\", \"@context\": ".repeat(n)
            + "{\"available\": \"http://example.org/r/available\"}" + "}}".repeat(n) + "}";
    Files.writeString(folder.resolve("deep.jsonld"), body);
    Path catalog = catalog(folder, "<uri name=\"https://example.org/deep.jsonld\" uri=\"deep.jsonld\"/>");
    List<Diagnostic> seen = resolves(settings(catalog), "https://example.org/deep.jsonld");
    assertEquals("context-unavailable", seen.get(0).code(), seen::toString);
    assertTrue(seen.get(0).message().contains("deeper than 1000 levels (at line 1, column"), seen::toString);
  }

  private static ContextSettings settings(Path catalog) {
    return ContextSettings.builder().catalog(catalog).build();
  }

  private static Path catalog(Path folder, String entry) throws IOException {
    return Files.writeString(folder.resolve("catalog-v001.xml"),
        "<catalog xmlns=\"urn:oasis:names:tc:entity:xmlns:xml:catalog\">\n  " + entry + "\n</catalog>\n");
  }

  private static List<Diagnostic> resolves(ContextSettings settings, String reference) {
    List<Diagnostic> seen = new ArrayList<>();
    Domain d = Fixtures.demoDomain(Fixtures.context("<", reference));
    try {
      LinkedNames names = ContextResolver.create(settings).resolve(d, seen::add);
      assertEquals(Optional.of("http://example.org/r/available"),
          names.iriOf(SymbolKind.PREDICATE, "available"));
    } catch (ContextException e) {
      assertFalse(seen.isEmpty(), e::toString);
    }
    return seen;
  }
}
