package org.pddls.jena.rdf;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.ByteArrayOutputStream;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.ModelFactory;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFParser;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.write.PddlWriter;
import org.pddls.core.write.WriterSettings;
import org.pddls.jena.json.Examples;
import org.pddls.jena.json.PddlJson;

/**
 * PDDLS → PDDL-JSON-LD text → RDF (Jena's JSON-LD 1.1 reader) → Turtle text → RDF → PDDLS gives an equal
 * model and the same canonical text, on every corpus file and example; the examples also through N-Triples
 * and through the JSON-LD text read back by the PDDL-JSON decoder.
 */
class PddlRdfRoundTripTest {
  private static final PddlRdf RDF = PddlRdf.create();
  private static final PddlWriter WRITER = PddlWriter.create(WriterSettings.PDDLS);

  /** The whole corpus: about 10 s on this machine, JSON-LD to RDF (Titanium) being most of it. */
  @TestFactory
  Stream<DynamicTest> corpusThroughTurtle() {
    Assumptions.assumeTrue(Examples.corpusPresent(), "IPC corpus absent (system property pddls.corpus): skipped");
    return tests(Examples.corpusFiles(), List.of(Lang.TURTLE));
  }

  @TestFactory
  Stream<DynamicTest> examplesThroughTurtleAndNTriples() {
    List<Path> files = Examples.exampleFiles();
    Assumptions.assumeFalse(files.isEmpty(), "no peer examples or scenarios found: skipped");
    return tests(files, List.of(Lang.TURTLE, Lang.NTRIPLES));
  }

  private static void roundTrip(Path file, Lang lang) {
    PddlDocument original = Examples.parse(file);
    String jsonLd = RDF.toJsonLdText(original);
    Model graph = RDF.jsonLdToRdf(jsonLd, file + ".jsonld", ErrorHandler.silent());
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    RDF.writeRdf(graph, lang, out);
    Model reread = ModelFactory.createDefaultModel();
    RDFParser.create().source(new StringReader(out.toString(StandardCharsets.UTF_8))).lang(lang).parse(reread);
    PddlDocument back = RDF.fromRdf(reread, file + ".ttl", ErrorHandler.silent());
    assertEquals(original, back, "model after JSON-LD and " + lang.getName());
    assertEquals(WRITER.write(original), WRITER.write(back), "canonical text after JSON-LD and RDF");
    PddlDocument fromJsonLd = PddlJson.create().read(jsonLd, file + ".jsonld", ErrorHandler.silent());
    assertEquals(original, fromJsonLd, "model after the JSON-LD text read as PDDL-JSON");
  }

  private static Stream<DynamicTest> tests(List<Path> files, List<Lang> langs) {
    List<DynamicTest> tests = new ArrayList<>();
    for (Path f : files) {
      for (Lang lang : langs) {
        tests.add(DynamicTest.dynamicTest(Examples.label(f) + " via " + lang.getName(), () -> roundTrip(f, lang)));
      }
    }
    return tests.stream();
  }
}
