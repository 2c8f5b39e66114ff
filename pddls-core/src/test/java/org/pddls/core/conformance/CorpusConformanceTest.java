package org.pddls.core.conformance;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.pddls.core.check.CheckSettings;
import org.pddls.core.check.ModelChecker;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.Severity;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;
import org.pddls.core.write.PddlWriter;
import org.pddls.core.write.WriterSettings;

/**
 * The front end on the IPC corpus ({@code pddls.corpus}, pairs in {@code MANIFEST.tsv}): each domain and
 * problem parses, passes the lenient checker without errors (the files are published, valid PDDL, so an
 * error would be the checker's), writes, parses back to an equal model, and the written text is a
 * fixpoint of writing.
 */
class CorpusConformanceTest {

  private static final PddlParser PARSER = PddlParser.create();
  private static final PddlWriter WRITER = PddlWriter.create(WriterSettings.PDDLS);
  private static final ModelChecker CHECKER = ModelChecker.create(CheckSettings.LENIENT);

  private final Map<String, Domain> domains = new ConcurrentHashMap<>();

  @TestFactory
  Stream<DynamicTest> everyCorpusPairRoundTrips() throws IOException {
    Path corpus = Path.of(System.getProperty("pddls.corpus", "../shared/corpus"));
    Path manifest = corpus.resolve("MANIFEST.tsv");
    Assumptions.assumeTrue(
        Files.isRegularFile(manifest),
        "IPC corpus absent (no " + manifest.toAbsolutePath() + "); set -Dpddls.corpus=DIR to run this suite");
    Map<String, List<String>> problemsByDomain = new LinkedHashMap<>();
    for (String line : Files.readAllLines(manifest)) {
      String[] row = line.split("\t");
      if (row.length < 4 || row[0].equals("id")) {
        continue;
      }
      problemsByDomain.computeIfAbsent(row[2], k -> new ArrayList<>()).add(row[3]);
    }
    List<DynamicTest> tests = new ArrayList<>();
    problemsByDomain.forEach(
        (domain, problems) -> {
          tests.add(DynamicTest.dynamicTest("domain " + domain, () -> domain(corpus, domain)));
          for (String problem : problems) {
            tests.add(
                DynamicTest.dynamicTest(
                    "problem " + problem, () -> problem(corpus, domain, problem)));
          }
        });
    return tests.stream();
  }

  private void domain(Path corpus, String file) {
    Domain domain = parsedDomain(corpus, file);
    List<Diagnostic> seen = new ArrayList<>();
    CHECKER.check(domain, seen::add);
    assertNoErrors(seen);
    roundTrip(domain, file);
  }

  private void problem(Path corpus, String domainFile, String file) {
    Problem problem = (Problem) PARSER.parse(corpus.resolve(file), ErrorHandler.silent());
    List<Diagnostic> seen = new ArrayList<>();
    CHECKER.check(problem, parsedDomain(corpus, domainFile), seen::add);
    assertNoErrors(seen);
    roundTrip(problem, file);
  }

  private Domain parsedDomain(Path corpus, String file) {
    return domains.computeIfAbsent(
        file, f -> (Domain) PARSER.parse(corpus.resolve(f), ErrorHandler.silent()));
  }

  private static void roundTrip(PddlDocument model, String file) {
    String written = WRITER.write(model);
    PddlDocument reparsed = PARSER.parse(written, "written " + file, ErrorHandler.silent());
    assertEquals(model, reparsed, "written form of " + file + " parses to a different model");
    assertEquals(written, WRITER.write(reparsed), "written form of " + file + " is not a fixpoint");
  }

  private static void assertNoErrors(List<Diagnostic> seen) {
    assertFalse(
        seen.stream().anyMatch(d -> d.severity() != Severity.WARNING),
        () -> String.join("\n", seen.stream().map(Diagnostic::format).toList()));
  }
}
