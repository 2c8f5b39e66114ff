package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * When {@code java -jar} runs the command in a JVM with the launcher's class cache, and with which command
 * line: the launcher's file name and options, the user's system properties and memory sizes passed on, and
 * every other case (other JVM options, no cache, an empty or stale one, PDDLS_CDS=0) left in this JVM.
 */
class CachedRelaunchTest {

  @TempDir Path dir;

  private Path jar;
  private Path java;

  @BeforeEach
  void files() throws IOException {
    jar = Files.writeString(dir.resolve("pddls-cli.jar"), "jar");
    java = Files.writeString(dir.resolve("java"), "java");
    Files.setLastModifiedTime(jar, FileTime.fromMillis(System.currentTimeMillis() - 60_000));
    Files.setLastModifiedTime(java, FileTime.fromMillis(System.currentTimeMillis() - 60_000));
  }

  @Test
  void tagIsPosixCksumOfTheJavaPath() {
    // printf '%s' PATH | cksum
    assertEquals(1987267927L, ClassCache.cksum(
        "/usr/lib/jvm/java-17-openjdk-amd64/bin/java".getBytes(StandardCharsets.UTF_8)));
    assertEquals(666444732L, ClassCache.cksum(
        "/usr/lib/jvm/temurin-25-jdk-amd64/bin/java".getBytes(StandardCharsets.UTF_8)));
    assertEquals(4294967295L, ClassCache.cksum(new byte[0]));
  }

  @Test
  void theCacheIsWhereTheLauncherPutsIt() throws IOException {
    long tag = ClassCache.cksum(java.toString().getBytes(StandardCharsets.UTF_8));
    assertEquals(dir.resolve("pddls-cli-" + tag + "-core.jsa"),
        ClassCache.locate(Map.of(), jar, java, 17, List.of("resolve")).file());
    assertEquals(dir.resolve("pddls-cli-" + tag + "-core.aot"), ClassCache.locate(Map.of(), jar, java, 25, List.of()).file());
    assertEquals(dir.resolve("pddls-cli-" + tag + "-plan.aot"), ClassCache.locate(Map.of(), jar, java, 25, List.of("plan")).file());
    assertEquals(dir.resolve("pddls-cli-" + tag + "-repo.aot"), ClassCache.locate(Map.of(), jar, java, 25, List.of("serve")).file());
    Path owx = Files.writeString(dir.resolve("ontology.owx"), "<Ontology/>");
    Path ttl = Files.writeString(dir.resolve("plain.ttl"), "<uri:a> a <uri:C> .");
    assertEquals(dir.resolve("pddls-cli-" + tag + "-owl.aot"),
        ClassCache.locate(Map.of(), jar, java, 25, List.of("resolve", "--kb", ttl + "," + owx)).file());
    assertEquals(dir.resolve("pddls-cli-" + tag + "-core.aot"),
        ClassCache.locate(Map.of(), jar, java, 25, List.of("ask", "--kb=" + ttl)).file());
    assertEquals(Path.of("/x/y.cache"),
        ClassCache.locate(Map.of("PDDLS_CDS_ARCHIVE", "/x/y.cache"), jar, java, 17, List.of("plan")).file());
  }

  @Test
  void aPlainJavaDashJarWithAUsableCacheRunsAsTheLauncherRunsIt() throws IOException {
    Path cache = cache(17, "resolve", "archive");
    List<String> args = List.of("resolve", "--domain", "d.pddls");
    List<String> expected = new ArrayList<>(List.of(java.toString(), "-XX:SharedArchiveFile=" + cache,
        "-Xshare:auto", "-Xlog:cds=off", "-Xlog:cds+dynamic=off"));
    expected.addAll(ClassCache.SHORT_COMMAND_OPTIONS);
    expected.addAll(List.of("-Dfoo=bar", "-Xmx2g", "-jar", jar.toString()));
    expected.addAll(args);
    assertEquals(Optional.of(expected), relaunch(Map.of(), List.of("-Dfoo=bar", "-Xmx2g"), 17, args));

    Path aot = cache(25, "plan", "cache");
    Path coreAot = cache(25, "check", "cache");
    List<String> plan = List.of("plan", "x");
    assertEquals(Optional.of(List.of(java.toString(), "-XX:AOTCache=" + aot, "-Xlog:aot*=off,cds*=off", "-jar",
        jar.toString(), "plan", "x")), relaunch(Map.of(), List.of(), 25, plan));
    assertEquals(Optional.of(List.of(java.toString(), "-XX:AOTCache=" + coreAot, "-Xlog:aot*=off,cds*=off", "-Xint",
        "-jar", jar.toString(), "check", "x")), relaunch(Map.of("PDDLS_JAVA_OPTS", " -Xint "), List.of(), 25,
        List.of("check", "x")));
  }

  @Test
  void everythingElseRunsHere() throws IOException {
    List<String> args = List.of("check", "x.pddl");
    assertEquals(Optional.empty(), relaunch(Map.of(), List.of(), 17, args), "no cache");
    Path cache = cache(17, "check", "archive");
    assertTrue(relaunch(Map.of(), List.of(), 17, args).isPresent());
    assertEquals(Optional.empty(), relaunch(Map.of("PDDLS_CDS", "0"), List.of(), 17, args));
    assertEquals(Optional.empty(), relaunch(Map.of(), List.of(), 17, List.of("serve", "--port", "0")),
        "a service stays in the process its supervisor signals");
    assertEquals(Optional.empty(), relaunch(Map.of("JAVA_TOOL_OPTIONS", "-javaagent:a.jar"), List.of(), 17, args));
    assertEquals(Optional.empty(), relaunch(Map.of("JDK_JAVA_OPTIONS", "-Xint"), List.of(), 17, args));
    for (String option : List.of("-agentlib:jdwp=transport=dt_socket", "-javaagent:a.jar", "-Xshare:off",
        "-XX:SharedArchiveFile=other.jsa", "-XX:AOTCache=a.aot", "-XX:StartFlightRecording", "-Xint")) {
      assertEquals(Optional.empty(), relaunch(Map.of(), List.of(option), 17, args), option);
    }
    assertEquals(Optional.empty(), CachedRelaunch.command(Map.of(), Optional.of(List.of("-cp", jar.toString(),
        "org.pddls.cli.Main", "check", "x.pddl")), Optional.of(jar), java, 17, args), "not started with -jar");
    assertEquals(Optional.empty(), CachedRelaunch.command(Map.of(), Optional.empty(), Optional.of(jar), java, 17,
        args), "command line unknown");
    assertEquals(Optional.empty(), CachedRelaunch.command(Map.of(), Optional.of(List.of("-jar", jar.toString(),
        "check", "x.pddl")), Optional.empty(), java, 17, args), "not loaded from a jar");

    Files.write(cache, new byte[0]);
    Files.setLastModifiedTime(cache, FileTime.fromMillis(System.currentTimeMillis()));
    assertEquals(Optional.empty(), relaunch(Map.of(), List.of(), 17, args), "an empty file: training failed");
    Files.writeString(cache, "archive");
    Files.setLastModifiedTime(cache, FileTime.fromMillis(System.currentTimeMillis() - 120_000));
    assertEquals(Optional.empty(), relaunch(Map.of(), List.of(), 17, args), "older than the jar");
    Files.setLastModifiedTime(cache, FileTime.fromMillis(System.currentTimeMillis()));
    Files.setLastModifiedTime(java, FileTime.fromMillis(System.currentTimeMillis() + 60_000));
    assertEquals(Optional.empty(), relaunch(Map.of(), List.of(), 17, args), "older than the java binary");
  }

  private Path cache(int feature, String command, String content) throws IOException {
    Path cache = ClassCache.locate(Map.of(), jar, java, feature, List.of(command)).file();
    Files.writeString(cache, content);
    return cache;
  }

  private Optional<List<String>> relaunch(Map<String, String> environment, List<String> jvmOptions, int feature,
      List<String> args) {
    List<String> line = new ArrayList<>(jvmOptions);
    line.add("-jar");
    line.add(jar.toString());
    line.addAll(args);
    return CachedRelaunch.command(new HashMap<>(environment), Optional.of(line), Optional.of(jar), java, feature,
        args);
  }
}
