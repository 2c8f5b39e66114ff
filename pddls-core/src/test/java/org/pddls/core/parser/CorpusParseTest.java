package org.pddls.core.parser;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.pddls.core.diag.PddlsException;
import org.pddls.core.diag.Severity;
import org.pddls.core.testing.Corpus;

/** Every .pddl file of the IPC corpus (System property pddls.corpus) parses without a syntax error. */
class CorpusParseTest {

  @TestFactory
  Stream<DynamicTest> everyCorpusFileParses() throws Exception {
    List<Path> files = Corpus.pddlFiles();
    PddlParser parser = PddlParser.create();
    return files.stream()
        .map(
            file ->
                DynamicTest.dynamicTest(
                    Corpus.name(file),
                    () -> {
                      try {
                        parser.parse(file, d -> assertTrue(d.severity() == Severity.WARNING, d.format()));
                      } catch (PddlsException e) {
                        throw new AssertionError("does not parse:\n" + e.getMessage(), e);
                      }
                    }));
  }
}
