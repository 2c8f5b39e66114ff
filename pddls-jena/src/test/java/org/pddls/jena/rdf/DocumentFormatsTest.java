package org.pddls.jena.rdf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.io.DocumentFormat;
import org.pddls.core.io.DocumentFormats;
import org.pddls.core.model.PddlDocument;
import org.pddls.jena.json.Examples;

/**
 * The four formats are found through the SPI, by name and extension, and what {@code pddls convert} does
 * with them holds: writing an example in a format and reading the file back gives what {@code --to pddls}
 * gives from the original, byte for byte.
 */
class DocumentFormatsTest {
  private static final DocumentFormats FORMATS = DocumentFormats.load();
  private static final List<String> NAMES = List.of("json", "jsonld", "turtle", "ntriples");

  @TempDir Path dir;

  @TestFactory
  Stream<DynamicTest> registeredByNameAndExtension() {
    return NAMES.stream().map(name -> DynamicTest.dynamicTest(name, () -> {
      DocumentFormat f = FORMATS.byName(name).orElseThrow(() -> new AssertionError("no format " + name));
      assertTrue(f.canRead() && f.canWrite());
      assertEquals(f, FORMATS.forFile(Path.of("x" + f.fileExtensions().get(0))).orElseThrow());
    }));
  }

  @TestFactory
  Stream<DynamicTest> convertBackGivesThePddlsOfTheOriginal() {
    List<Path> files = Examples.exampleFiles();
    Assumptions.assumeFalse(files.isEmpty(), "no peer examples or scenarios found: skipped");
    DocumentFormat pddls = FORMATS.byName("pddls").orElseThrow();
    List<DynamicTest> tests = new ArrayList<>();
    for (Path file : files) {
      for (String name : NAMES) {
        tests.add(DynamicTest.dynamicTest(Examples.label(file) + " via " + name, () -> {
          PddlDocument original = pddls.read(file, ErrorHandler.silent());
          DocumentFormat f = FORMATS.byName(name).orElseThrow();
          Path converted = dir.resolve("doc" + f.fileExtensions().get(0));
          try (OutputStream out = Files.newOutputStream(converted)) {
            f.write(original, out);
          }
          PddlDocument back = FORMATS.forFile(converted).orElseThrow().read(converted, ErrorHandler.silent());
          assertEquals(text(pddls, original), text(pddls, back));
        }));
      }
    }
    return tests.stream();
  }

  private static String text(DocumentFormat f, PddlDocument d) throws Exception {
    var out = new java.io.ByteArrayOutputStream();
    f.write(d, out);
    return out.toString(java.nio.charset.StandardCharsets.UTF_8);
  }
}
