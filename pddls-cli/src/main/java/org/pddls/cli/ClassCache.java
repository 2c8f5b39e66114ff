package org.pddls.cli;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

/**
 * Where the launcher ({@code src/main/dist/pddls}) keeps its class cache for a jar and a java binary, and how
 * a JVM is started with it: the same rules as the script, so that {@code java -jar} finds the file the
 * launcher made. Java 25 and newer: an AOT cache ({@code .aot}, {@code -XX:AOTCache}); 17-24: a class-data
 * archive ({@code .jsa}, {@code -XX:SharedArchiveFile}). The file is {@code PDDLS_CDS_ARCHIVE} (one for every
 * command), else {@code pddls-cli-TAG-FAMILY.KIND} beside the jar when that folder is writable, else in {@code
 * ${XDG_CACHE_HOME:-$HOME/.cache}/pddls}; TAG is the POSIX {@code cksum} of the java binary's real path, FAMILY
 * the command's {@link #family}.
 */
record ClassCache(Path file, int javaFeature) {

  /** The launcher's JVM options for commands other than {@code plan} (see the script for the figures). */
  static final List<String> SHORT_COMMAND_OPTIONS =
      List.of("-XX:TieredStopAtLevel=1", "-XX:+UseSerialGC", "-XX:CICompilerCount=1", "-XX:-UsePerfData");

  /**
   * The family of commands whose cache a command line uses: {@code plan}; {@code repo} for the repository's
   * commands and the service; for every other (check, convert, resolve, ask, validate, help) {@code owl} when
   * its knowledge looks like it needs the OWL API and HermiT ({@link OwlNeedHint}), else {@code core}. A JVM
   * loads every class of its cache at start, so each family's cache holds only what its commands load.
   */
  static String family(List<String> args) {
    String first = args.isEmpty() ? null : args.get(0);
    if ("plan".equals(first)) {
      return "plan";
    }
    if ("repo".equals(first) || "serve".equals(first)) {
      return "repo";
    }
    return OwlNeedHint.knowledgeFiles(args.toArray(String[]::new)).stream()
        .anyMatch(f -> Files.isRegularFile(f) && OwlNeedHint.needsOwl(f)) ? "owl" : "core";
  }

  /**
   * The cache for {@code jar}, {@code javaBinary} (its real path) and the command line {@code args}, as the
   * launcher names it.
   */
  static ClassCache locate(Map<String, String> environment, Path jar, Path javaBinary, int javaFeature,
      List<String> args) {
    String kind = javaFeature >= 25 ? "aot" : "jsa";
    String given = environment.get("PDDLS_CDS_ARCHIVE");
    if (given != null && !given.isEmpty()) {
      return new ClassCache(Path.of(given), javaFeature);
    }
    String name = "pddls-cli-" + cksum(javaBinary.toString().getBytes(StandardCharsets.UTF_8)) + "-"
        + family(args) + "." + kind;
    Path folder = jar.toAbsolutePath().getParent();
    if (folder != null && Files.isWritable(folder)) {
      return new ClassCache(folder.resolve(name), javaFeature);
    }
    String xdg = environment.get("XDG_CACHE_HOME");
    Path cacheHome = xdg != null && !xdg.isEmpty() ? Path.of(xdg)
        : Path.of(environment.getOrDefault("HOME", System.getProperty("user.home")), ".cache");
    return new ClassCache(cacheHome.resolve("pddls").resolve(name), javaFeature);
  }

  /**
   * Whether the launcher would use the file as it is: not empty (an empty file says a training failed) and not
   * older than the jar or the java binary (then the launcher makes it again).
   */
  boolean usableFor(Path jar, Path javaBinary) {
    try {
      if (!Files.isRegularFile(file) || Files.size(file) == 0) {
        return false;
      }
      var made = Files.getLastModifiedTime(file);
      return Files.getLastModifiedTime(jar).compareTo(made) <= 0
          && Files.getLastModifiedTime(javaBinary).compareTo(made) <= 0;
    } catch (IOException e) {
      return false;
    }
  }

  /**
   * The options that start a JVM with this file, quietly: a file the JVM rejects (another jar, damaged) is
   * passed over without a word, as in the launcher.
   */
  List<String> useOptions() {
    if (javaFeature >= 25) {
      return List.of("-XX:AOTCache=" + file, "-Xlog:aot*=off,cds*=off");
    }
    return List.of("-XX:SharedArchiveFile=" + file, "-Xshare:auto", "-Xlog:cds=off", "-Xlog:cds+dynamic=off");
  }

  /**
   * The launcher's tuning for a command line: none for {@code plan} and {@code serve} (a search, a service's
   * warm requests, gain from the optimizing compiler), else the short commands' options.
   */
  static List<String> tuningFor(Map<String, String> environment, String firstArgument) {
    String chosen = environment.get("PDDLS_JAVA_OPTS");
    if (chosen != null) {
      String trimmed = chosen.trim();
      return trimmed.isEmpty() ? List.of() : List.of(trimmed.split("\\s+"));
    }
    return "plan".equals(firstArgument) || "serve".equals(firstArgument) ? List.of() : SHORT_COMMAND_OPTIONS;
  }

  /** POSIX {@code cksum}'s CRC of {@code data} (what the launcher tags its files with). */
  static long cksum(byte[] data) {
    long crc = 0;
    for (byte b : data) {
      crc = step(crc, b & 0xff);
    }
    for (long length = data.length; length != 0; length >>>= 8) {
      crc = step(crc, (int) (length & 0xff));
    }
    return ~crc & 0xffffffffL;
  }

  private static long step(long crc, int octet) {
    long c = crc ^ ((long) octet << 24);
    for (int i = 0; i < 8; i++) {
      c = (c & 0x80000000L) != 0 ? (c << 1) ^ 0x04c11db7L : c << 1;
    }
    return c & 0xffffffffL;
  }
}
