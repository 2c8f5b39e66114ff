package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** convert loads a referenced context as check does: reported at the reference, loaded with --allow-*. */
class ConvertContextTest {

  @TempDir Path dir;

  private Path domain() throws IOException {
    Files.writeString(dir.resolve("ctx.jsonld"), "{\"@context\": {\"ex\": \"http://example.org/k#\", \"item\": \"ex:Item\"}}");
    return Files.writeString(dir.resolve("d.pddls"),
        "(define (domain d)\n  (:context \"ctx.jsonld\")\n  (:requirements :typing)\n  (:types item)\n"
            + "  (:predicates (p ?x - item)))\n");
  }

  @Test
  void anUnloadableContextIsReportedAtItsReference() throws IOException {
    Path d = domain();
    CliRun r = CliRun.run("convert", d.toString(), "--to", "turtle");
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().startsWith(d + ":2:13: error: cannot load context"), r::toString);
    assertTrue(r.err().contains("[context-unavailable]") && r.err().contains("--allow-folder DIR"), r::toString);
    assertFalse(r.err().contains("<document>") || r.err().contains("rdf-syntax")
        || r.err().contains("ContextSettings."), r::toString);
  }

  @Test
  void anAllowedContextGivesTheGraphItsIris() throws IOException {
    Path d = domain();
    assertConvertedWith("<http://example.org/k#Item>", "convert", d.toString(), "--to", "turtle", "--allow-folder",
        dir.toString());
  }

  /** JSON-LD with the context embedded: the referenced document loaded as for Turtle, by folder or catalog. */
  @Test
  void anAllowedContextIsEmbeddedInJsonLd() throws IOException {
    Path d = domain();
    assertConvertedWith("\"http://example.org/k#Item\"", "convert", d.toString(), "--to", "jsonld", "--allow-folder",
        dir.toString());
    Files.createDirectories(dir.resolve("k"));
    Files.move(dir.resolve("ctx.jsonld"), dir.resolve("k/ctx.jsonld"));
    Path byIri = Files.writeString(dir.resolve("byiri.pddls"), Files.readString(d)
        .replace("\"ctx.jsonld\"", "\"https://example.org/ctx.jsonld\""));
    Path catalog = Files.writeString(dir.resolve("catalog-v001.xml"), """
        <catalog xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
          <uri name="https://example.org/ctx.jsonld" uri="k/ctx.jsonld"/>
        </catalog>
        """);
    assertConvertedWith("\"http://example.org/k#Item\"", "convert", byIri.toString(), "--to", "jsonld", "--catalog",
        catalog.toString());
  }

  /** The command succeeds and its output holds {@code iri}, the context's meaning of the domain's type. */
  private static void assertConvertedWith(String iri, String... args) {
    CliRun r = CliRun.run(args);
    assertEquals(0, r.exitCode(), r::toString);
    assertTrue(r.out().contains(iri), r::toString);
  }

  @Test
  void libraryHintsNameTheOptions() {
    assertEquals("raise --timeout or simplify the query", LibraryHints.forCommandLine(
        org.pddls.core.diag.Diagnostic.error(Reporter.TOOL, "x", "m", "raise CpSettings.timeout or simplify the query")).hint());
    assertEquals("raise the cap (--max-rule-results) or narrow the rule", LibraryHints.forCommandLine(
        org.pddls.core.diag.Diagnostic.error(Reporter.TOOL, "x", "m",
            "raise the cap (pddls: --max-rule-results; library: CpSettings.maxResults) or narrow the rule")).hint());
  }
}
