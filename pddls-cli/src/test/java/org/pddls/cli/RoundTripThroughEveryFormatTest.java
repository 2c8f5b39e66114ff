package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.io.DocumentFormat;
import org.pddls.core.io.DocumentFormats;

/**
 * Whatever formats the class path brings (pddls-jena adds JSON, JSON-LD, RDF), {@code convert} takes a
 * scenario there and back to the same canonical PDDLS, with no change to the command.
 */
class RoundTripThroughEveryFormatTest {

  private static final String[] FILES = {
    "pegs-and-holes/domain.pddls", "pegs-and-holes/problem.pddls", "stacking/domain.pddls", "stacking/problem.pddls"
  };

  @TempDir Path dir;

  @TestFactory
  Stream<DynamicTest> thereAndBack() {
    return DocumentFormats.load().all().stream()
        .filter(f -> f.canRead() && f.canWrite() && !f.name().equals("pddls"))
        .flatMap(f -> Stream.of(FILES).map(file -> DynamicTest.dynamicTest(f.name() + ": " + file, () -> roundTrip(f, file))));
  }

  private void roundTrip(DocumentFormat format, String file) throws IOException {
    String[] parts = file.split("/");
    String input = Fixtures.path(parts[0], parts[1]);
    String extension = format.fileExtensions().isEmpty() ? ".out" : format.fileExtensions().get(0);
    Path middle = dir.resolve(parts[0] + "-" + parts[1].replace(".pddls", "") + extension);

    CliRun there = CliRun.run("convert", input, "--to", format.name(), "-o", middle.toString());
    assertEquals(0, there.exitCode(), there::toString);
    CliRun back = CliRun.run("convert", middle.toString(), "--from", format.name(), "--to", "pddls");
    assertEquals(0, back.exitCode(), back::toString);
    String expected = CliRun.run("convert", input, "--to", "pddls").out();
    if (format.name().equals("pddl")) {
      // Plain PDDL has lost the context on purpose: compare with the canonical form without it.
      expected = CliRun.run("convert", input, "--to", "pddl").out();
      assertEquals(expected, CliRun.run("convert", middle.toString(), "--to", "pddl").out());
      return;
    }
    assertEquals(expected, back.out(), () -> "there and back through " + format.name());
  }
}
