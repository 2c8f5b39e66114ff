package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.FileTime;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The packaged launcher ({@code target/pddls}, run with {@code sh}) against the packaged jar, as users run
 * them: the same output and exit codes, with and without its class cache (the class-data archive on Java
 * 17-24, the AOT cache on 25+, each tested where such a JDK is installed), the cache made on first use and
 * again for a newer jar, and which Java it runs. Runs after {@code package} (failsafe), since it needs both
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
    return viaLauncher(launcher, args);
  }

  private static List<String> viaLauncher(Path script, String... args) {
    List<String> c = new ArrayList<>(List.of("sh", script.toString()));
    c.addAll(List.of(args));
    return c;
  }

  private static List<String> viaJar(String... args) {
    return viaJar(Path.of(System.getProperty("java.home"), "bin", "java"), jar, args);
  }

  private static List<String> viaJar(Path java, Path jarFile, String... args) {
    List<String> c = new ArrayList<>(List.of(java.toString(), "-jar", jarFile.toString()));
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
  void firstRunMakesTheArchiveWherePddlsCdsArchiveSays() throws Exception {
    Path archive = dir.resolve("cache").resolve("pddls.cache");
    Map<String, String> env = Map.of("PDDLS_CDS_ARCHIVE", archive.toString(), "JAVA_HOME", System.getProperty("java.home"));
    List<String> example = example();
    Run first = run(env, viaLauncher(example.toArray(String[]::new)));
    assertEquals(0, first.exitCode(), first::toString);
    assertTrue(Files.size(archive) > 1_000_000, "an archive of the jar's classes at " + archive);
    Run second = run(env, viaLauncher(example.toArray(String[]::new)));
    Run direct = run(Map.of(), viaJar(example.toArray(String[]::new)));
    assertEquals(direct, second);
    assertEquals(direct, first);
    assertTrue(direct.out().contains("(insertable CylindricalPillar_1 CylindricalHole_4)"), direct::toString);
  }

  /**
   * Per kind of Java: the class-data archive on 17-24, the AOT cache on 25 and newer. Made beside the jar on
   * the first run and then used (the JVM's class-loading log says where each class came from); a jar newer
   * than the file makes it again; a file the JVM rejects (the jar changed under it, or damaged) is passed
   * over without a word. Output and exit code are always those of {@code java -jar} with the same Java.
   */
  @ParameterizedTest(name = "Java {0}-{1}")
  @CsvSource({"17, 24, jsa", "25, 1000, aot"})
  void cacheIsMadeOnFirstUseRebuiltForANewerJarAndPassedOverWhenRejected(int min, int max, String kind)
      throws Exception {
    Optional<InstalledJdks.Jdk> found = InstalledJdks.find(min, max);
    assumeTrue(found.isPresent(), "no JDK " + min + "-" + max + " installed (set pddls.it.jdks to a JDK home): skipped");
    InstalledJdks.Jdk jdk = found.get();
    Path dist = Files.createDirectories(dir.resolve("dist"));
    Path copiedLauncher = Files.copy(launcher, dist.resolve("pddls"));
    Path copiedJar = Files.copy(jar, dist.resolve("pddls-cli.jar"));
    Map<String, String> env = Map.of("PDDLS_JAVA", jdk.java().toString());
    String[] example = example().toArray(String[]::new);
    Run direct = run(Map.of(), viaJar(jdk.java(), copiedJar, example));
    assertEquals(0, direct.exitCode(), direct::toString);

    Run first = run(env, viaLauncher(copiedLauncher, example));
    assertEquals(direct, first);
    Path cache = onlyCache(dist, kind);
    assertTrue(Files.size(cache) > 1_000_000, "a cache of the jar's classes at " + cache);

    Path log = dir.resolve("class-load.log");
    Map<String, String> logged = new HashMap<>(env);
    logged.put("PDDLS_JAVA_OPTS", "-Xlog:class+load=info:file=" + log);
    Run used = run(logged, viaLauncher(copiedLauncher, example));
    assertEquals(direct.out(), used.out());
    assertEquals(direct.exitCode(), used.exitCode());
    assertTrue(Files.readString(log).lines().anyMatch(l -> l.contains(" org.pddls.cli.PddlsCommand ")
        && l.contains("source: shared objects file")), "the launcher's classes come from " + cache);

    // The jar changed under the cache, with an older time stamp: the JVM rejects the cache, quietly.
    FileTime made = Files.getLastModifiedTime(cache);
    Files.setLastModifiedTime(copiedJar, FileTime.fromMillis(made.toMillis() - 60_000));
    assertEquals(direct, run(env, viaLauncher(copiedLauncher, example)));
    assertEquals(made, Files.getLastModifiedTime(onlyCache(dist, kind)), "a cache newer than the jar is kept");

    // Damaged: the same.
    assertTrue(cache.toFile().setWritable(true), "writable: " + cache);
    Files.write(cache, new byte[4096], StandardOpenOption.TRUNCATE_EXISTING);
    Files.setLastModifiedTime(cache, made);
    assertEquals(direct, run(env, viaLauncher(copiedLauncher, example)));

    // A jar newer than the cache: made again.
    Files.setLastModifiedTime(cache, FileTime.fromMillis(System.currentTimeMillis() - 120_000));
    Files.setLastModifiedTime(copiedJar, FileTime.fromMillis(System.currentTimeMillis() - 60_000));
    assertEquals(direct, run(env, viaLauncher(copiedLauncher, example)));
    Path remade = onlyCache(dist, kind);
    assertTrue(Files.size(remade) > 1_000_000, "made again at " + remade);
    assertTrue(Files.getLastModifiedTime(remade).compareTo(Files.getLastModifiedTime(copiedJar)) > 0,
        "the new cache is newer than the jar");
  }

  /**
   * {@code java -jar} with the cache the launcher made for that jar and that Java: the command runs in a JVM
   * that maps it (its class-loading log, asked for through PDDLS_JAVA_OPTS, which the relaunched JVM takes as
   * the launcher does), with exactly the output and exit code of {@code java -jar} without it.
   */
  @ParameterizedTest(name = "Java {0}-{1}")
  @CsvSource({"17, 24, jsa", "25, 1000, aot"})
  void javaDashJarUsesTheLaunchersCache(int min, int max, String kind) throws Exception {
    Optional<InstalledJdks.Jdk> found = InstalledJdks.find(min, max);
    assumeTrue(found.isPresent(), "no JDK " + min + "-" + max + " installed (set pddls.it.jdks to a JDK home): skipped");
    InstalledJdks.Jdk jdk = found.get();
    Path dist = Files.createDirectories(dir.resolve("dist"));
    Path copiedLauncher = Files.copy(launcher, dist.resolve("pddls"));
    Path copiedJar = Files.copy(jar, dist.resolve("pddls-cli.jar"));
    String[] example = example().toArray(String[]::new);
    Run without = run(Map.of("PDDLS_CDS", "0"), viaJar(jdk.java(), copiedJar, example));
    assertEquals(0, without.exitCode(), without::toString);
    assertEquals(without, run(Map.of("PDDLS_JAVA", jdk.java().toString()), viaLauncher(copiedLauncher, example)));
    onlyCache(dist, kind);

    Path log = dir.resolve("class-load.log");
    Run with = run(Map.of("PDDLS_JAVA_OPTS", "-Xlog:class+load=info:file=" + log), viaJar(jdk.java(), copiedJar, example));
    assertEquals(without, with);
    assertTrue(Files.readString(log).lines().anyMatch(l -> l.contains(" org.pddls.cli.PddlsCommand ")
        && l.contains("source: shared objects file")), "java -jar's command maps the launcher's cache");
    Run bad = run(Map.of(), viaJar(jdk.java(), copiedJar, "check", dir.resolve("missing.pddl").toString()));
    assertEquals(run(Map.of("PDDLS_CDS", "0"), viaJar(jdk.java(), copiedJar, "check",
        dir.resolve("missing.pddl").toString())), bad);
    assertEquals(2, bad.exitCode(), bad::toString);
  }

  @Test
  void javaIsPddlsJavaThenJavaHomeThenThePath() throws Exception {
    Optional<InstalledJdks.Jdk> older = InstalledJdks.find(17, 24);
    Optional<InstalledJdks.Jdk> newer = InstalledJdks.find(25, 1000);
    assumeTrue(older.isPresent() && newer.isPresent(), "needs a JDK 17-24 and a JDK 25+ (pddls.it.jdks): skipped");
    String a = older.get().home().toString();
    String path = newer.get().home().resolve("bin") + ":/usr/bin:/bin";
    assertEquals("Java " + newer.get().feature(), javaOf(Map.of("PDDLS_JAVA", newer.get().java().toString(), "JAVA_HOME", a)));
    assertEquals("Java " + older.get().feature(), javaOf(Map.of("JAVA_HOME", a, "PATH", path)));
    assertEquals("Java " + newer.get().feature(), javaOf(Map.of("PATH", path)));
    assertEquals("Java " + older.get().feature(), javaOf(Map.of("PATH", older.get().home().resolve("bin") + ":/usr/bin:/bin", "JAVA_HOME", "")));
  }

  /** The feature version the launcher's Java reports in {@code --version} ("Java 25"). */
  private String javaOf(Map<String, String> environment) throws Exception {
    Map<String, String> env = new HashMap<>(environment);
    env.put("PDDLS_CDS", "0");
    env.putIfAbsent("JAVA_HOME", "");
    Run version = run(env, viaLauncher("--version"));
    assertEquals(0, version.exitCode(), version::toString);
    String line = version.out().lines().filter(l -> l.startsWith("Java ")).findFirst().orElseThrow();
    return line.replaceFirst("^(Java \\d+).*", "$1");
  }

  private static Path onlyCache(Path folder, String kind) throws IOException {
    try (Stream<Path> files = Files.list(folder)) {
      List<Path> caches = files.filter(f -> f.getFileName().toString().endsWith("." + kind)).toList();
      assertEquals(1, caches.size(), "one ." + kind + " file in " + folder + ": " + caches);
      return caches.get(0);
    }
  }

  private static List<String> example() {
    List<String> example = new ArrayList<>(List.of("resolve", "--quiet"));
    example.addAll(Fixtures.example("pegs-and-holes"));
    return example;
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
