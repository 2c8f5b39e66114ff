package org.pddls.core.check;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.Severity;

/**
 * One negative check per line of {@code check/negative.tsv}: the fixture gives a diagnostic of the expected
 * code at the expected place, an error in both modes, or (a benchmark quirk) a warning that strict mode
 * turns into an error.
 */
class NegativeCheckTest {

  @TestFactory
  Stream<DynamicTest> negativeManifest() throws IOException {
    return Files.readAllLines(Fixtures.dir().resolve("negative.tsv")).stream()
        .filter(line -> !line.startsWith("#") && !line.startsWith("fixture\t") && !line.isBlank())
        .map(line -> line.split("\t"))
        .map(row -> DynamicTest.dynamicTest(row[0] + " -> " + row[2] + " (" + row[4] + ")", () -> verify(row)));
  }

  private static void verify(String[] row) {
    String fixture = "negative/" + row[0];
    String domain = row[1].equals("-") ? null : row[1];
    String code = row[2];
    String position = row[3];
    boolean quirk = row[4].equals("quirk");

    Fixtures.Outcome lenient = Fixtures.check(fixture, domain, CheckSettings.LENIENT);
    assertEquals(!quirk, lenient.rejected(), "lenient rejects: " + lenient.diagnostics());
    assertReported(lenient, quirk ? Severity.WARNING : Severity.ERROR, code, position);

    Fixtures.Outcome strict = Fixtures.check(fixture, domain, CheckSettings.STRICT);
    assertTrue(strict.rejected(), "strict accepted: " + strict.diagnostics());
    assertReported(strict, Severity.ERROR, code, position);
  }

  private static void assertReported(
      Fixtures.Outcome outcome, Severity severity, String code, String position) {
    boolean found =
        outcome.diagnostics().stream()
            .anyMatch(
                d -> d.severity() == severity
                    && d.code().equals(code)
                    && (d.span().line() + ":" + d.span().column()).equals(position)
                    && !d.message().isBlank()
                    && !d.hint().isBlank());
    assertTrue(
        found,
        "expected " + severity + " " + code + " at " + position + ", got:\n"
            + String.join("\n", outcome.diagnostics().stream().map(Diagnostic::format).toList()));
  }
}
