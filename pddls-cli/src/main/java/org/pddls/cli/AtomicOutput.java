package org.pddls.cli;

import java.io.BufferedOutputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFileAttributeView;
import org.pddls.core.diag.Deadline;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.SourceSpan;

/**
 * The one way a command writes an output file (-o, --out): completely or not at all. A regular file (or a
 * new one) is written into a temporary file in its folder (same file system, so the move is a rename), then
 * moved over it; a failure leaves it as it was. A special file (a device such as /dev/null, a FIFO, a
 * socket) is never replaced: the content is rendered in full, then written into it; opening a FIFO waits for
 * its reader, as shell redirection does, but no longer than the command's deadline. A folder in the way is
 * bad input. A symbolic link is followed, so the file it points to is replaced and the link stays.
 *
 * <p>A new file gets the permissions any new file of the user gets (the umask applies); a replaced file
 * keeps its own.
 */
final class AtomicOutput {

  /** What produces the content; may throw unchecked exceptions, which abort the write. */
  @FunctionalInterface
  interface Content {
    void writeTo(OutputStream out) throws IOException;
  }

  private AtomicOutput() {}

  /** Writes {@code target}; bad targets and failures end in an {@link InputException} naming it. */
  static void write(Path target, Content content) {
    write(target, content, Deadline.NONE, null, () -> { });
  }

  /**
   * Like {@link #write(Path, Content)}, bounded by the command's {@code deadline} (given by {@code option})
   * where the write itself can wait: a FIFO nobody reads; {@code waiting} runs once when it has waited a second.
   */
  static void write(Path target, Content content, Deadline deadline, String option, Runnable waiting) {
    Path file = destination(target);
    try {
      if (Files.exists(file) && !Files.isRegularFile(file)) {
        writeSpecial(target, file, content, deadline, option, waiting);
        return;
      }
      replace(file, content);
    } catch (IOException e) {
      throw cannotWrite(target, e);
    } catch (UncheckedIOException e) {
      throw cannotWrite(target, e.getCause());
    }
  }

  /** Refuses a target that cannot be written (a folder), before the command does its work. */
  static void checkTarget(Path target) {
    destination(target);
  }

  /** The file to write: {@code target}, or what its symbolic link points to; a folder is refused. */
  private static Path destination(Path target) {
    refuseEmpty(target);
    Path absolute = target.toAbsolutePath().normalize();
    if (absolute.getFileName() == null || Files.isDirectory(absolute)) {
      throw refused(target, "is a folder, not a file", "give a file name, e.g. " + suggestion(absolute));
    }
    if (Files.isSymbolicLink(absolute)) {
      try {
        return Files.exists(absolute) ? absolute.toRealPath() : absolute;
      } catch (IOException e) {
        throw cannotWrite(target, e);
      }
    }
    return absolute;
  }

  private static void replace(Path file, Content content) throws IOException {
    Path folder = file.getParent();
    if (!Files.isDirectory(folder)) {
      throw new NoSuchFileException(folder.toString());
    }
    TempFiles.removeStale(folder);
    Path temp = TempFiles.newFile(folder, file.getFileName().toString());
    try {
      keepPermissions(file, temp);
      try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(temp))) {
        content.writeTo(out);
      }
      move(temp, file);
    } finally {
      TempFiles.release(temp);
    }
  }

  /** Rendered in full first, so that a failure while rendering writes nothing into it. */
  private static void writeSpecial(Path target, Path file, Content content, Deadline deadline, String option,
      Runnable waiting) throws IOException {
    ByteArrayOutputStream buffer = new ByteArrayOutputStream();
    content.writeTo(buffer);
    try (OutputStream out = SpecialFiles.openForWriting(file, deadline, waiting)) {
      if (out == null) {
        throw refused(target, "no process opened this FIFO for reading before the deadline ("
            + Seconds.describe(deadline.budget()) + ")", "start its reader first, or raise " + option);
      }
      buffer.writeTo(out);
    }
  }

  /** A replaced file keeps its mode (the user may have made it private, or group-writable). */
  private static void keepPermissions(Path file, Path temp) throws IOException {
    PosixFileAttributeView view = Files.getFileAttributeView(temp, PosixFileAttributeView.class);
    if (view != null && Files.exists(file, LinkOption.NOFOLLOW_LINKS)) {
      view.setPermissions(Files.getPosixFilePermissions(file));
    }
  }

  static void move(Path from, Path to) throws IOException {
    try {
      Files.move(from, to, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
    } catch (AtomicMoveNotSupportedException e) {
      Files.move(from, to, StandardCopyOption.REPLACE_EXISTING);
    }
  }

  private static String suggestion(Path folder) {
    return folder.resolve("out.txt").toString();
  }

  /**
   * An empty output path ({@code -o "$OUT"} with OUT unset) would be the current folder: refused rather than
   * written into (or over the files of) wherever the command runs.
   */
  static void refuseEmpty(Path given) {
    if (given.toString().isEmpty()) {
      throw new InputException(Diagnostic.error(new SourceSpan("pddls", 0, 0, 0, 0), "cannot-write",
          "the output path is empty", "give a file or folder name"));
    }
  }

  static InputException refused(Path target, String problem, String hint) {
    return new InputException(
        Diagnostic.error(new SourceSpan(target.toString(), 0, 0, 0, 0), "cannot-write", problem, hint));
  }

  static InputException cannotWrite(Path target, IOException e) {
    return refused(target, "cannot write: " + describe(e), "check the path and the free space");
  }

  static String describe(IOException e) {
    if (e instanceof NoSuchFileException) {
      return "no such folder: " + e.getMessage();
    }
    if (e instanceof AccessDeniedException) {
      return "permission denied: " + e.getMessage();
    }
    if (e instanceof FileSystemException fs && fs.getReason() != null) {
      return fs.getReason() + (fs.getFile() == null ? "" : ": " + fs.getFile());
    }
    String message = e.getMessage();
    return e.getClass().getSimpleName() + (message == null ? "" : " " + message);
  }
}
