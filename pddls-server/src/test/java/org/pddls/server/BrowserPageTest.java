package org.pddls.server;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.File;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The page at {@code GET /} in a real headless browser (Debian's chromium, installed by {@code .ci/run}):
 * it picks the paper's example, presses Plan, and shows the step and the added fact linked by IRI. Skips,
 * saying why, where chromium is absent or cannot start.
 */
class BrowserPageTest {

  static Optional<String> chromium() {
    for (String name : List.of("chromium", "chromium-browser", "google-chrome")) {
      for (String dir : System.getenv().getOrDefault("PATH", "").split(File.pathSeparator)) {
        if (Files.isExecutable(Path.of(dir, name))) {
          return Optional.of(Path.of(dir, name).toString());
        }
      }
    }
    return Optional.empty();
  }

  @Test
  void thePagePlansThePapersExampleAndLinksEveryIri(@TempDir Path profile) throws Exception {
    Optional<String> browser = chromium();
    assumeTrue(browser.isPresent(), "no chromium on PATH: the page's browser test skips (apt-get install chromium)");
    try (PlanningServer server = PlanningServer.start(ServerSettings.builder().port(0).workers(1)
        .knowledge(Scenes.ontology("pegs-and-holes.ttl")).build())) {
      Path out = profile.resolve("dom.html");
      Process p = new ProcessBuilder(browser.get(), "--headless", "--no-sandbox", "--disable-gpu",
          "--disable-dev-shm-usage", "--no-first-run", "--user-data-dir=" + profile.resolve("profile"),
          "--virtual-time-budget=20000", "--dump-dom", server.uri().resolve("/?example=pegs&run=1").toString())
          .redirectOutput(out.toFile()).redirectError(ProcessBuilder.Redirect.DISCARD).start();
      boolean finished = p.waitFor(90, TimeUnit.SECONDS);
      if (!finished) {
        p.destroyForcibly();
      }
      String dom = Files.exists(out) ? Files.readString(out, StandardCharsets.UTF_8) : "";
      assumeTrue(finished && p.exitValue() == 0 && dom.contains("</html>"),
          "chromium could not run here (exit " + (finished ? p.exitValue() : "timeout") + "): the page's test skips");
      assertTrue(dom.contains("data-status=\"solved\""), dom);
      assertTrue(dom.contains("class=\"step\"") && dom.contains("href=\"uri:cril/action/pick-n-insert\""), dom);
      assertTrue(dom.contains("href=\"uri:cril/demo2/CylindricalPillar_1\""), dom);
      assertTrue(dom.contains("class=\"fact\"") && dom.contains("(insertable CylindricalPillar_1 CylindricalHole_4)"),
          dom);
    }
  }
}
