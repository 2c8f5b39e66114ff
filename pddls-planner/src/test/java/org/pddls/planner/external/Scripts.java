package org.pddls.planner.external;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;

/** Fake planners: executable shell scripts written by the tests. */
final class Scripts {

  private Scripts() {}

  static Path write(Path directory, String name, String body) throws IOException {
    Path script = directory.resolve(name);
    Files.writeString(script, "#!/bin/sh\n" + body + "\n");
    Files.setPosixFilePermissions(script, PosixFilePermissions.fromString("rwxr-xr-x"));
    return script;
  }

  /** The processes this JVM started that are still alive: after a run there must be none. */
  static List<ProcessHandle> leftoverProcesses() {
    return ProcessHandle.current().descendants().filter(ProcessHandle::isAlive).toList();
  }

  static List<Path> contents(Path directory) throws IOException {
    try (var files = Files.list(directory)) {
      return files.toList();
    }
  }
}
