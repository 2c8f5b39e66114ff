package org.pddls.planner.internal.ground;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Ground action counts against Fast Downward's translator, loosely: FD also drops actions by its mutex
 * and relevance analyses (actions on objects the goal does not care about), which this grounder does not
 * do, so ours may be larger, but by a small factor only.
 */
@Tag("slow")
class FastDownwardComparisonTest {

  static final String FD = System.getenv().getOrDefault("PDDLS_FAST_DOWNWARD",
      "/root/.pyenv/versions/3.11.7/lib/python3.11/site-packages/up_fast_downward/downward/fast-downward.py");
  static final Pattern OPERATORS = Pattern.compile("Translator operators: (\\d+)");

  @ParameterizedTest(name = "{0}/{1}")
  @CsvSource({
      "ipc-1998--gripper-round-1-strips, instance-1.pddl",
      "ipc-2000--logistics-strips-typed, instance-1.pddl",
      "ipc-2002--depots-strips-automatic, instance-2.pddl",
      "ipc-2002--satellite-strips-automatic, instance-2.pddl",
      "ipc-2004--airport-nontemporal-adl, instance-2.pddl",
      "ipc-2000--schedule-adl-typed, instance-1.pddl",
      "ipc-2008--elevator-sequential-satisficing-strips, instance-1.pddl",
      "ipc-2014--child-snack-sequential-satisficing, instance-1.pddl",
      "ipc-2014--city-car-sequential-satisficing, instance-1.pddl",
      "data-network-sat18-strips, p01.pddl",
      "caldera-sat18-adl, p06.pddl",
  })
  void actionCountsAreWithinASmallFactorOfFastDownwards(String folder, String problem) throws Exception {
    String corpus = System.getProperty("pddls.corpus");
    Assumptions.assumeTrue(corpus != null && Files.isDirectory(Path.of(corpus, folder)), "corpus not found; skipping");
    Assumptions.assumeTrue(Files.isRegularFile(Path.of(FD)), "Fast Downward not found at " + FD + "; skipping");
    Path domain = Path.of(corpus, folder, "domain.pddl");
    Path instance = Path.of(corpus, folder, problem);
    int fd = fastDownwardOperators(domain, instance);
    int ours = Grounder.ground(Pddl.domain(domain), Pddl.problem(instance)).task().actions().size();
    System.out.printf("FD-COMPARE\t%s\t%s\tours=%d\tfd=%d\tratio=%.2f%n", folder, problem, ours, fd, (double) ours / fd);
    assertTrue(ours <= 3 * fd + 10 && 3 * ours + 10 >= fd, "ours " + ours + " vs Fast Downward " + fd);
  }

  static int fastDownwardOperators(Path domain, Path problem) throws IOException, InterruptedException {
    Path dir = Files.createTempDirectory("pddls-fd");
    try {
      Process p = new ProcessBuilder("python3", FD, "--translate", domain.toString(), problem.toString())
          .directory(dir.toFile()).redirectErrorStream(true).start();
      String out = new String(p.getInputStream().readAllBytes());
      Assumptions.assumeTrue(p.waitFor(120, TimeUnit.SECONDS), "Fast Downward timed out");
      Matcher m = OPERATORS.matcher(out);
      Assumptions.assumeTrue(m.find(), "Fast Downward did not report its operators");
      return Integer.parseInt(m.group(1));
    } finally {
      try (var files = Files.walk(dir)) {
        files.sorted(java.util.Comparator.reverseOrder()).forEach(f -> f.toFile().delete());
      }
    }
  }
}
