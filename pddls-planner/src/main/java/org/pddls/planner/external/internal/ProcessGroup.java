package org.pddls.planner.external.internal;

import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.stream.Stream;

/**
 * An external command in a process group of its own, so that what it leaves behind can be found and
 * killed. A planner may start a background child that outlives it; once the planner has exited, that
 * child is adopted by init and is no descendant of anything we started, but it keeps its process group.
 * On Linux (with {@code setsid} and {@code /proc}) the command is started through {@code setsid}, which
 * makes it the leader of a new group whose id is its pid; elsewhere it runs as it is and only its
 * descendants can be found. A group of its own no longer gets the terminal's Ctrl-C with the JVM, so the
 * groups still running when the JVM stops are killed by a shutdown hook.
 */
final class ProcessGroup {

  private static final Optional<Path> SETSID = Stream.of("/usr/bin/setsid", "/bin/setsid").map(Path::of)
      .filter(Files::isExecutable).findFirst().filter(p -> Files.isDirectory(Path.of("/proc", "self")));

  private static final Set<Long> RUNNING = ConcurrentHashMap.newKeySet();

  static {
    if (SETSID.isPresent()) {
      Runtime.getRuntime().addShutdownHook(new Thread(() -> RUNNING.forEach(ProcessGroup::killMembers),
          "pddls-planner-groups"));
    }
  }

  private ProcessGroup() {}

  /** The group {@code leader} leads is running: killed if the JVM stops before {@link #kill}. */
  static void started(long leader) {
    if (SETSID.isPresent()) {
      RUNNING.add(leader);
    }
  }

  /**
   * {@code command} started as the leader of a new group, or unchanged where that cannot be done or where
   * its program cannot be found here (then starting it fails as it would without a group, with the JDK's
   * own message, instead of {@code setsid}'s).
   */
  static List<String> ownGroup(List<String> command) {
    if (SETSID.isEmpty() || command.isEmpty() || findable(command.get(0)).isEmpty()) {
      return command;
    }
    List<String> wrapped = new ArrayList<>(command.size() + 1);
    wrapped.add(SETSID.get().toString());
    wrapped.addAll(command);
    return wrapped;
  }

  /** Kills, with SIGKILL, every process still in the group {@code leader} led (itself included). */
  static void kill(long leader) {
    if (SETSID.isEmpty()) {
      return;
    }
    killMembers(leader);
    RUNNING.remove(leader);
  }

  private static void killMembers(long leader) {
    for (long pid : members(leader)) {
      ProcessHandle.of(pid).ifPresent(ProcessHandle::destroyForcibly);
    }
  }

  /** The pids of the processes whose process group is {@code group}, read from {@code /proc}. */
  static List<Long> members(long group) {
    List<Long> pids = new ArrayList<>();
    try (Stream<Path> entries = Files.list(Path.of("/proc"))) {
      entries.forEach(entry -> {
        String name = entry.getFileName().toString();
        if (!name.chars().allMatch(Character::isDigit)) {
          return;
        }
        try {
          String stat = Files.readString(entry.resolve("stat"));
          // "pid (command) state ppid pgrp ...": the command may hold blanks and parentheses.
          String[] after = stat.substring(stat.lastIndexOf(')') + 2).split(" ", 4);
          if (after.length >= 3 && Long.parseLong(after[2]) == group) {
            pids.add(Long.parseLong(name));
          }
        } catch (IOException | RuntimeException e) {
          // The process ended while we looked: nothing to kill.
        }
      });
    } catch (IOException e) {
      return pids;
    }
    return pids;
  }

  /** The program as the operating system would find it: an absolute path, or a bare name on the PATH. */
  private static Optional<Path> findable(String program) {
    if (program.indexOf('/') >= 0) {
      Path p = Path.of(program);
      return p.isAbsolute() && Files.isExecutable(p) ? Optional.of(p) : Optional.empty();
    }
    String path = Optional.ofNullable(System.getenv("PATH")).orElse("");
    for (String dir : path.split(File.pathSeparator)) {
      if (!dir.isEmpty()) {
        Path p = Path.of(dir, program);
        if (Files.isExecutable(p) && !Files.isDirectory(p)) {
          return Optional.of(p);
        }
      }
    }
    return Optional.empty();
  }
}
