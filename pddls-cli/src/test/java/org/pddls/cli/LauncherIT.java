package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The packaged launcher ({@code target/pddls}, run with {@code sh}) against the packaged jar, as users run
 * them: the same output and exit codes, with and without its class-data archive, and the archive made on
 * first use where {@code PDDLS_CDS_ARCHIVE} says. Runs after {@code package} (failsafe), since it needs both
 * files.
 */
class LauncherIT {

  private static Path launcher;
  private static Path jar;

  @TempDir Path dir;

  private record Run(int exitCode, String out, String err) {}

  @BeforeAll
  static void packaged() {
    Path target = Path.of(System.getProperty("pddls.cli.target", "target"));
    launcher = target.resolve("pddls");
    jar = target.resolve("pddls-cli.jar");
    assertTrue(Files.isRegularFile(launcher) && Files.isRegularFile(jar),
        "package first: expected " + launcher + " and " + jar);
  }

  private static Run run(Map<String, String> environment, List<String> command) throws IOException, InterruptedException {
    ProcessBuilder pb = new ProcessBuilder(command);
    pb.environment().putAll(environment);
    Path out = Files.createTempFile("pddls-launcher", ".out");
    Path err = Files.createTempFile("pddls-launcher", ".err");
    try {
      Process p = pb.redirectOutput(out.toFile()).redirectError(err.toFile()).start();
      assertTrue(p.waitFor(5, TimeUnit.MINUTES), "timed out: " + command);
      return new Run(p.exitValue(), Files.readString(out, StandardCharsets.UTF_8), Files.readString(err, StandardCharsets.UTF_8));
    } finally {
      Files.deleteIfExists(out);
      Files.deleteIfExists(err);
    }
  }

  private static List<String> viaLauncher(String... args) {
    List<String> c = new ArrayList<>(List.of("sh", launcher.toString()));
    c.addAll(List.of(args));
    return c;
  }

  private static List<String> viaJar(String... args) {
    List<String> c = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
        "-jar", jar.toString()));
    c.addAll(List.of(args));
    return c;
  }

  @Test
  void badInputGivesTheJarsDiagnosticAndExitCodeWithoutAnArchive() throws Exception {
    Path bad = Files.writeString(dir.resolve("bad.pddl"), "(define (domain d)\n  (:action a :parameters (?x\n");
    Map<String, String> noArchive = Map.of("PDDLS_CDS", "0");
    Run launched = run(noArchive, viaLauncher("check", bad.toString()));
    Run direct = run(Map.of(), viaJar("check", bad.toString()));
    assertEquals(2, launched.exitCode(), launched::toString);
    assertEquals(direct, launched);
    assertTrue(launched.err().contains(bad + ":"), launched::toString);
  }

  @Test
  void firstRunMakesTheArchiveAndResolvesAsTheJarDoes() throws Exception {
    Path archive = dir.resolve("cache").resolve("pddls.jsa");
    Map<String, String> env = Map.of("PDDLS_CDS_ARCHIVE", archive.toString(), "JAVA_HOME", System.getProperty("java.home"));
    List<String> example = new ArrayList<>(List.of("resolve", "--quiet"));
    example.addAll(Fixtures.example("pegs-and-holes"));
    Run first = run(env, viaLauncher(example.toArray(String[]::new)));
    assertEquals(0, first.exitCode(), first::toString);
    assertTrue(Files.size(archive) > 1_000_000, "an archive of the jar's classes at " + archive);
    Run second = run(env, viaLauncher(example.toArray(String[]::new)));
    Run direct = run(Map.of(), viaJar(example.toArray(String[]::new)));
    assertEquals(direct, second);
    assertEquals(direct, first);
    assertTrue(direct.out().contains("(insertable CylindricalPillar_1 CylindricalHole_4)"), direct::toString);
  }

  @Test
  void versionAndUnknownCommandKeepTheirExitCodes() throws Exception {
    Map<String, String> noArchive = Map.of("PDDLS_CDS", "0");
    Run version = run(noArchive, viaLauncher("--version"));
    assertEquals(0, version.exitCode(), version::toString);
    assertTrue(version.out().startsWith("pddls "), version::toString);
    Run unknown = run(noArchive, viaLauncher("no-such-command"));
    assertEquals(run(Map.of(), viaJar("no-such-command")), unknown);
    assertEquals(2, unknown.exitCode(), unknown::toString);
  }
}
