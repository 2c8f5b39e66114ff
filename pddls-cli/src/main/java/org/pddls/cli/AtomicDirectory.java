package org.pddls.cli;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.InterruptedIOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.SourceSpan;

/**
 * Writes a set of files into a folder completely or not at all. Every target is checked before anything is
 * written (a folder or a special file where a file goes is bad input); every file is written into a
 * temporary folder (beside a new target folder, inside an existing one: the same file system, so moves are
 * renames); only when all are written are they moved into place. A new target folder appears in one rename.
 * In an existing one, each old file is moved aside and the new one moved in; should a move fail, the files
 * already replaced are put back, so the folder holds the old set again. Its other files are left alone.
 */
final class AtomicDirectory {

  private final Path given;
  private final Path target;
  private final Map<String, AtomicOutput.Content> files = new LinkedHashMap<>();

  AtomicDirectory(Path target) {
    this.given = target;
    this.target = target.toAbsolutePath().normalize();
  }

  AtomicDirectory file(String name, AtomicOutput.Content content) {
    files.put(name, content);
    return this;
  }

  /** Writes the set; a bad target or a failure ends in an {@link InputException} naming the target. */
  void commit() {
    checkTargets();
    try {
      Path parent = target.getParent();
      Files.createDirectories(parent);
      TempFiles.removeStale(parent);
      boolean exists = Files.isDirectory(target);
      if (exists) {
        TempFiles.removeStale(target);
      }
      Path temp = exists ? TempFiles.newFolder(target, "out") : TempFiles.newFolder(parent, target.getFileName().toString());
      try {
        writeAll(temp);
        if (exists) {
          replaceSet(temp);
        } else {
          AtomicOutput.move(temp, target);
        }
      } finally {
        TempFiles.release(temp);
      }
    } catch (IOException e) {
      throw AtomicOutput.cannotWrite(given, e);
    } catch (UncheckedIOException e) {
      throw AtomicOutput.cannotWrite(given, e.getCause());
    }
  }

  /**
   * Every problem with the targets, before anything is written or replaced; commands call it before their
   * work too, so that a folder in the way is reported before minutes of reasoning.
   */
  void checkTargets() {
    AtomicOutput.refuseEmpty(given);
    if (target.getParent() == null) {
      throw AtomicOutput.refused(given, "is the root folder: outputs are not written there",
          "give a folder of its own, e.g. --out resolved/");
    }
    if (Files.exists(target) && !Files.isDirectory(target)) {
      throw new InputException(Diagnostic.error(new SourceSpan(given.toString(), 0, 0, 0, 0),
          "out-not-a-folder", "exists and is not a folder", "give a folder for --out"));
    }
    if (!Files.isDirectory(target)) {
      return;
    }
    List<Diagnostic> problems = new ArrayList<>();
    for (String name : files.keySet()) {
      Path file = target.resolve(name);
      // Only a regular file is replaced. A folder or a device would be lost; a symbolic link would be
      // replaced by a file while its target kept the old content, and writing through it would put one
      // file of the set outside DIR, where the set cannot be replaced as one.
      if (Files.exists(file, LinkOption.NOFOLLOW_LINKS) && !Files.isRegularFile(file, LinkOption.NOFOLLOW_LINKS)) {
        String what = Files.isSymbolicLink(file) ? "a symbolic link"
            : Files.isDirectory(file, LinkOption.NOFOLLOW_LINKS) ? "a folder" : "a special file";
        problems.add(Diagnostic.error(new SourceSpan(given.resolve(name).toString(), 0, 0, 0, 0),
            "out-in-the-way", "is " + what + ", where the output file " + name + " goes (nothing was written)",
            "move it away, or give another folder for --out"));
      }
    }
    if (!problems.isEmpty()) {
      throw new InputException(problems);
    }
  }

  /**
   * Old files go into {@code temp/.old/} as the new ones come in, one pair of renames per file; a failure
   * undoes the pairs done so far.
   */
  private void replaceSet(Path temp) throws IOException {
    Path old = Files.createDirectory(temp.resolve(".old"));
    List<String> replaced = new ArrayList<>();
    List<String> movedAside = new ArrayList<>();
    try {
      for (String name : files.keySet()) {
        Path file = target.resolve(name);
        if (Files.exists(file, LinkOption.NOFOLLOW_LINKS)) {
          AtomicOutput.move(file, old.resolve(name));
          movedAside.add(name);
        }
        AtomicOutput.move(temp.resolve(name), file);
        replaced.add(name);
      }
    } catch (IOException | RuntimeException e) {
      for (String name : replaced) {
        try {
          Files.deleteIfExists(target.resolve(name));
        } catch (IOException | RuntimeException undo) {
          e.addSuppressed(undo);
        }
      }
      for (String name : movedAside) {
        try {
          AtomicOutput.move(old.resolve(name), target.resolve(name));
        } catch (IOException | RuntimeException undo) {
          e.addSuppressed(undo);
        }
      }
      throw e;
    }
  }

  /**
   * Writes the files side by side, one thread each up to the processors there are: the contents are
   * independent. Waits for every writer before it returns or throws (the first failure in file order), so
   * that nothing writes into the temporary folder once it is deleted.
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

  /** Created without explicit permissions: the umask applies, as to any file the user creates. */
  private static void write(Path file, AtomicOutput.Content content) throws IOException {
    try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(file))) {
      content.writeTo(out);
    }
  }
}
