package org.pddls.jena.json;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.write.PddlWriter;
import org.pddls.core.write.WriterSettings;

/** PDDLS → PDDL-JSON text → PDDLS gives an equal model and the same canonical text, on every input. */
class PddlJsonRoundTripTest {
  private static final PddlJson JSON = PddlJson.create();
  private static final PddlWriter WRITER = PddlWriter.create(WriterSettings.PDDLS);

  @TestFactory
  Stream<DynamicTest> corpusRoundTrips() {
    Assumptions.assumeTrue(Examples.corpusPresent(), "IPC corpus absent (system property pddls.corpus): skipped");
    return tests(Examples.corpusFiles());
  }

  @TestFactory
  Stream<DynamicTest> exampleRoundTrips() {
    List<Path> files = Examples.exampleFiles();
    Assumptions.assumeFalse(files.isEmpty(), "no peer examples or scenarios found: skipped");
    return tests(files);
  }

  static void roundTrip(Path file) {
    PddlDocument original = Examples.parse(file);
    String text = JSON.toJson(original);
    PddlDocument back = JSON.read(text, file + ".json", ErrorHandler.silent());
    assertEquals(original, back, "model after PDDL-JSON");
    assertEquals(WRITER.write(original), WRITER.write(back), "canonical text after PDDL-JSON");
  }

  private static Stream<DynamicTest> tests(List<Path> files) {
    List<DynamicTest> tests = new ArrayList<>();
    for (Path f : files) {
      tests.add(DynamicTest.dynamicTest(Examples.label(f), () -> roundTrip(f)));
    }
    return tests.stream();
  }
}
