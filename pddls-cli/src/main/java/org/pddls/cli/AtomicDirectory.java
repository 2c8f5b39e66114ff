package org.pddls.cli;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;

/**
 * Writes a set of files into a folder completely or not at all: every file goes into a temporary folder
 * beside the target (same file system, so moves are renames); only when all are written are they moved into
 * place. A new target folder appears in one rename; in an existing one, the files are replaced one rename
 * each and its other files are left alone. A failure while writing leaves the target as it was.
 */
final class AtomicDirectory {

  private final Path target;
  private final Map<String, AtomicOutput.Content> files = new LinkedHashMap<>();

  AtomicDirectory(Path target) {
    this.target = target.toAbsolutePath();
  }

  AtomicDirectory file(String name, AtomicOutput.Content content) {
    files.put(name, content);
    return this;
  }

  void commit() throws IOException {
    Path parent = target.getParent();
    Files.createDirectories(parent);
    Path temp = Files.createTempDirectory(parent, "." + target.getFileName() + ".");
    try {
      usualPermissions(temp, "rwxr-xr-x");
      for (Map.Entry<String, AtomicOutput.Content> f : files.entrySet()) {
        Path file = temp.resolve(f.getKey());
        try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(file))) {
          f.getValue().writeTo(out);
        }
        usualPermissions(file, "rw-r--r--");
      }
      if (!Files.exists(target)) {
        move(temp, target);
        return;
      }
      for (String name : files.keySet()) {
        move(temp.resolve(name), target.resolve(name));
      }
    } finally {
      deleteTree(temp);
    }
  }

  private static void move(Path from, Path to) throws IOException {
    try {
      Files.move(from, to, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
    } catch (AtomicMoveNotSupportedException e) {
      Files.move(from, to, StandardCopyOption.REPLACE_EXISTING);
    }
  }

  /** Temporary files and folders are private; the output should look like anything the user writes. */
  private static void usualPermissions(Path path, String permissions) throws IOException {
    PosixFileAttributeView view = Files.getFileAttributeView(path, PosixFileAttributeView.class);
    if (view != null) {
      view.setPermissions(PosixFilePermissions.fromString(permissions));
    }
  }

  private static void deleteTree(Path folder) throws IOException {
    if (!Files.exists(folder)) {
      return;
    }
    List<Path> paths = new ArrayList<>();
    try (Stream<Path> walk = Files.walk(folder)) {
      walk.forEach(paths::add);
    }
    for (int i = paths.size() - 1; i >= 0; i--) {
      Files.deleteIfExists(paths.get(i));
    }
  }
}
