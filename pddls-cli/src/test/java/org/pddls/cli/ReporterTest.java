package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.SourceSpan;

/** Diagnostics stay readable: at most 100 per file, long names cut. */
class ReporterTest {

  @Test
  void diagnosticsPerFileAreCappedAndCounted() {
    StringWriter text = new StringWriter();
    Reporter reporter = new Reporter(new PrintWriter(text, true));
    for (int i = 1; i <= 250; i++) {
      reporter.report(Diagnostic.error(SourceSpan.at("plan.txt", i, 1), "bad", "step " + i, ""));
    }
    reporter.report(Diagnostic.error(SourceSpan.at("other.pddl", 1, 1), "bad", "one", ""));
    reporter.finish();
    String[] lines = text.toString().split("\n");
    assertEquals(102, lines.length, text::toString);
    assertEquals("plan.txt: ... and 150 more diagnostics (the first 100 are shown)", lines[101]);
    assertEquals(251, reporter.errorCount(), "all are counted");
  }

  @Test
  void longWordsAreAbbreviated() {
    String name = "n".repeat(20_000_000 / 1000);
    String line = Reporter.abbreviateWords("f.pddl:1:2: error: '" + name + "' is not declared; '" + name + "' [x]");
    assertTrue(line.contains("'" + "n".repeat(80) + "…(20000 chars)'"), line);
    assertTrue(line.length() < 300, line);
  }

  @Test
  void aPlanWithManyBadStepsPrintsAHundred(@TempDir Path dir) throws IOException {
    Path plan = Files.writeString(dir.resolve("plan.txt"), "garbage )(\n".repeat(5000));
    CliRun r = CliRun.run("validate", Fixtures.path("stacking", "domain.pddls"), Fixtures.path("stacking", "problem.pddls"),
        plan.toString());
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().lines().count() <= 102, () -> r.err().lines().count() + " lines");
  }
}
