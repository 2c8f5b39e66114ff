package org.pddls.core.parser;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.pddls.core.diag.PddlsException;
import org.pddls.core.diag.Severity;

/** Every .pddl file of the IPC corpus (System property pddls.corpus) parses without a syntax error. */
class CorpusParseTest {

  @TestFactory
  Stream<DynamicTest> everyCorpusFileParses() throws Exception {
    String corpus = System.getProperty("pddls.corpus");
    Assumptions.assumeTrue(
        corpus != null && Files.isDirectory(Path.of(corpus)), "IPC corpus absent (pddls.corpus=" + corpus + ")");
    List<Path> files;
    try (Stream<Path> walk = Files.walk(Path.of(corpus))) {
      files = walk.filter(p -> p.toString().endsWith(".pddl")).sorted().toList();
    }
    PddlParser parser = PddlParser.create();
    return files.stream()
        .map(
            file ->
                DynamicTest.dynamicTest(
                    Path.of(corpus).relativize(file).toString(),
                    () -> {
                      try {
                        parser.parse(file, d -> assertTrue(d.severity() == Severity.WARNING, d.format()));
                      } catch (PddlsException e) {
                        throw new AssertionError("does not parse:\n" + e.getMessage(), e);
                      }
                    }));
  }
}
