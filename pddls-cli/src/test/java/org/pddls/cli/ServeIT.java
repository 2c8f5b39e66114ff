package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

/**
 * {@code pddls serve} from the packaged jar, as users run it: its first stdout line names the port the
 * system chose, it answers there, and SIGTERM stops it with exit 0.
 */
class ServeIT {

  @Test
  void listensOnAFreePortAndStopsCleanlyOnSigterm() throws Exception {
    Path jar = Path.of(System.getProperty("pddls.cli.target", "target")).resolve("pddls-cli.jar");
    assertTrue(Files.isRegularFile(jar), "package first: expected " + jar);
    Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-Xmx512m",
        "-jar", jar.toString(), "serve", "--port", "0", "--workers", "1")
        .redirectError(ProcessBuilder.Redirect.DISCARD).start();
    try {
      BufferedReader out = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8));
      String first = out.readLine();
      Matcher m = Pattern.compile("pddls serve: listening on (http://127\\.0\\.0\\.1:(\\d+)/)").matcher(first);
      assertTrue(m.matches(), first);
      assertTrue(Integer.parseInt(m.group(2)) > 0, first);
      HttpResponse<String> health = HttpClient.newHttpClient().send(
          HttpRequest.newBuilder(URI.create(m.group(1)).resolve("/health")).timeout(Duration.ofSeconds(30)).build(),
          HttpResponse.BodyHandlers.ofString());
      assertEquals(200, health.statusCode(), health.body());
      p.destroy();  // SIGTERM
      assertTrue(p.waitFor(60, TimeUnit.SECONDS), "still running after SIGTERM");
      assertEquals(0, p.exitValue());
    } finally {
      p.destroyForcibly();
    }
  }
}
