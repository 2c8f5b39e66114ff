package org.pddls.cli;

import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * {@code java -jar pddls-cli.jar ...} with the launcher's class cache: a JVM started without options cannot
 * map the cache (a manifest passes no JVM options), and then loads, verifies and links some 6,000 classes
 * from the jar, about two thirds of a small {@code resolve}. When the launcher has made a usable cache for
 * this jar and this java binary ({@link ClassCache}), the command runs in a second JVM started as the
 * launcher starts it; this one only waits for it, with the same standard input, output and error, and exits
 * with its exit code (a stop signal is passed on). What the command prints and returns is the jar's either
 * way; the cache only changes the speed.
 *
 * <p>Only a plain {@code java [-D..|-Xmx..|-Xms..|-Xss..] -jar pddls-cli.jar} relaunches: any other JVM option
 * (an agent, a debugger, a class cache of the caller's, flight recording), {@code JAVA_TOOL_OPTIONS} or
 * {@code JDK_JAVA_OPTIONS}, or {@code PDDLS_CDS=0} keeps the command in this JVM, as does a missing, empty
 * or stale cache: {@code java -jar} never makes one (the launcher does, on its first run). {@code serve} stays
 * too: a service starts once, and its supervisor's signals must reach the process that holds the port.
 */
final class CachedRelaunch {

  private CachedRelaunch() {}

  /** Runs the command in a JVM with the cache and exits with its code, or returns (run it here). */
  static void runIfCached(String[] args) {
    Optional<List<String>> command;
    try {
      command = command(System.getenv(), ProcessHandle.current().info().arguments().map(List::of),
          jarOfThisClass(), Path.of(System.getProperty("java.home"), "bin", "java").toRealPath(),
          Runtime.version().feature(), List.of(args));
    } catch (IOException | RuntimeException e) {
      return;
    }
    if (command.isEmpty()) {
      return;
    }
    Process child;
    try {
      child = new ProcessBuilder(command.get()).inheritIO().start();
    } catch (IOException e) {
      return;
    }
    Thread passOn = new Thread(() -> {
      if (child.isAlive()) {
        child.destroy();
        try {
          child.waitFor();
        } catch (InterruptedException e) {
          Thread.currentThread().interrupt();
        }
      }
    }, "pddls-relaunch-stop");
    Runtime.getRuntime().addShutdownHook(passOn);
    int code;
    try {
      code = child.waitFor();
    } catch (InterruptedException e) {
      code = ExitCodes.INTERNAL_ERROR;
    }
    System.exit(code);
  }

  /**
   * The command line of the JVM to run, or empty to run here. {@code jvmCommandLine}: this JVM's arguments
   * after the java binary, when known.
   */
  static Optional<List<String>> command(Map<String, String> environment, Optional<List<String>> jvmCommandLine,
      Optional<Path> jar, Path javaBinary, int javaFeature, List<String> args) {
    if ("0".equals(environment.get("PDDLS_CDS")) || jar.isEmpty() || jvmCommandLine.isEmpty()
        || !isEmpty(environment.get("JAVA_TOOL_OPTIONS")) || !isEmpty(environment.get("JDK_JAVA_OPTIONS"))) {
      return Optional.empty();
    }
    if (!args.isEmpty() && "serve".equals(args.get(0))) {
      return Optional.empty();
    }
    List<String> line = jvmCommandLine.get();
    int dashJar = line.indexOf("-jar");
    if (dashJar < 0 || dashJar + 1 >= line.size() || line.size() - dashJar - 2 != args.size()) {
      return Optional.empty();
    }
    List<String> options = line.subList(0, dashJar);
    if (!options.stream().allMatch(CachedRelaunch::passedOn)) {
      return Optional.empty();
    }
    ClassCache cache = ClassCache.locate(environment, jar.get(), javaBinary, javaFeature, args);
    if (!cache.usableFor(jar.get(), javaBinary)) {
      return Optional.empty();
    }
    List<String> command = new ArrayList<>();
    command.add(javaBinary.toString());
    command.addAll(cache.useOptions());
    command.addAll(ClassCache.tuningFor(environment, args.isEmpty() ? null : args.get(0)));
    command.addAll(options);
    command.add("-jar");
    command.add(jar.get().toString());
    command.addAll(args);
    return Optional.of(command);
  }

  /** The JVM options a relaunch passes on: system properties and memory sizes, nothing that acts on the JVM. */
  private static boolean passedOn(String option) {
    return option.startsWith("-D") || option.startsWith("-Xmx") || option.startsWith("-Xms")
        || option.startsWith("-Xss");
  }

  private static boolean isEmpty(String value) {
    return value == null || value.isBlank();
  }

  /** The jar this class was loaded from, if it was loaded from a jar. */
  private static Optional<Path> jarOfThisClass() {
    try {
      var source = CachedRelaunch.class.getProtectionDomain().getCodeSource();
      if (source == null) {
        return Optional.empty();
      }
      Path p = Path.of(source.getLocation().toURI());
      return p.getFileName() != null && p.getFileName().toString().endsWith(".jar")
          ? Optional.of(p.toAbsolutePath()) : Optional.empty();
    } catch (URISyntaxException | RuntimeException e) {
      return Optional.empty();
    }
  }
}
