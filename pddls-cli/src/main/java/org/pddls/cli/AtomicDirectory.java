package org.pddls.cli;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.InterruptedIOException;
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
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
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
      writeAll(temp);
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

  /**
   * Writes the files side by side, one thread each up to the processors there are: the contents are
   * independent (at the scaled pegs and holes, N = 1000, problem.pddl is 6.6 MB and resolution.jsonld 64 MB,
   * a few tenths of a second each). Waits for every writer before it returns or throws (the first failure in
   * file order), so that nothing writes into the temporary folder once it is deleted.
   */
  private void writeAll(Path temp) throws IOException {
    int threads = Math.min(files.size(), Runtime.getRuntime().availableProcessors());
    if (threads <= 1) {
      for (Map.Entry<String, AtomicOutput.Content> f : files.entrySet()) {
        write(temp.resolve(f.getKey()), f.getValue());
      }
      return;
    }
    ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
      Thread t = new Thread(r, "pddls-write");
      t.setDaemon(true);
      return t;
    });
    try {
      List<Future<Void>> writes = new ArrayList<>();
      for (Map.Entry<String, AtomicOutput.Content> f : files.entrySet()) {
        Path file = temp.resolve(f.getKey());
        writes.add(pool.submit(() -> {
          write(file, f.getValue());
          return null;
        }));
      }
      Throwable first = null;
      for (Future<Void> w : writes) {
        try {
          w.get();
        } catch (ExecutionException e) {
          first = first == null ? e.getCause() : first;
        } catch (InterruptedException e) {
          Thread.currentThread().interrupt();
          first = first == null ? new InterruptedIOException("interrupted while writing") : first;
        }
      }
      if (first instanceof IOException io) {
        throw io;
      }
      if (first instanceof RuntimeException re) {
        throw re;
      }
      if (first instanceof Error err) {
        throw err;
      }
    } finally {
      pool.shutdownNow();
    }
  }

  private static void write(Path file, AtomicOutput.Content content) throws IOException {
    try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(file))) {
      content.writeTo(out);
    }
    usualPermissions(file, "rw-r--r--");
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
