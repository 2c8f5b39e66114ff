package org.pddls.planner.external.internal;

import java.io.FilterWriter;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileVisitResult;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.SimpleFileVisitor;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.Locale;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.write.PddlWriter;
import org.pddls.core.write.WriterSettings;
import org.pddls.planner.PlanningException;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A fresh temporary directory for one run of an external planner, holding the plain PDDL domain and
 * problem and whatever the planner writes. Closing deletes it with everything in it, so a planner's
 * leftovers (FD's {@code output.sas}, plan files) never outlive the run, timeouts and errors included.
 */
public final class Workspace implements AutoCloseable {

  private static final Logger LOG = LoggerFactory.getLogger(Workspace.class);
  private static final PddlWriter WRITER = PddlWriter.create(WriterSettings.PLAIN_PDDL);

  private final Path directory;

  private Workspace(Path directory) {
    this.directory = directory;
  }

  /** Creates a directory under {@code parent} (the system's temp directory when null). */
  public static Workspace create(Path parent) {
    try {
      Path directory = parent == null
          ? Files.createTempDirectory("pddls-planner-")
          : Files.createTempDirectory(parent, "pddls-planner-");
      return new Workspace(directory);
    } catch (IOException e) {
      throw new PlanningException("cannot create a temporary directory for the planner: " + e.getMessage(), e);
    }
  }

  public Path directory() {
    return directory;
  }

  public Path file(String name) {
    return directory.resolve(name);
  }

  /**
   * Writes domain and problem as plain PDDL (no {@code :context}) to {@code domain.pddl} and
   * {@code problem.pddl}, all in lower case: PDDL names are case-insensitive but ENHSP's are not (it
   * rejects IPC's depots, whose objects are typed {@code Depot} and declared {@code depot}); the plan's
   * names get the domain's spelling back when it is read.
   */
  public void writeTask(Domain domain, Problem problem) {
    write(domain, file("domain.pddl"));
    write(problem, file("problem.pddl"));
  }

  private static void write(org.pddls.core.model.PddlDocument document, Path file) {
    try (Writer out = new LowerCaseWriter(Files.newBufferedWriter(file, StandardCharsets.UTF_8))) {
      WRITER.write(document, out);
    } catch (IOException | UncheckedIOException e) {
      throw new PlanningException("cannot write " + file + ": " + e.getMessage(), e);
    }
  }

  @Override
  public void close() {
    try {
      deleteRecursively(directory);
    } catch (IOException e) {
      // Nothing the caller can do about it; the planner's answer is still good.
      LOG.warn("could not delete the planner's temporary directory {}: {}", directory, e.toString());
    }
  }

  private static void deleteRecursively(Path root) throws IOException {
    if (!Files.exists(root)) {
      return;
    }
    Files.walkFileTree(root, new SimpleFileVisitor<>() {
      @Override
      public FileVisitResult visitFile(Path file, BasicFileAttributes attrs) throws IOException {
        Files.deleteIfExists(file);
        return FileVisitResult.CONTINUE;
      }

      @Override
      public FileVisitResult visitFileFailed(Path file, IOException e) throws IOException {
        if (e instanceof NoSuchFileException) {
          return FileVisitResult.CONTINUE;
        }
        throw e;
      }

      @Override
      public FileVisitResult postVisitDirectory(Path dir, IOException e) throws IOException {
        Files.deleteIfExists(dir);
        return FileVisitResult.CONTINUE;
      }
    });
  }

  /** Lower-cases what it streams, so that large problems are never held as one string. */
  private static final class LowerCaseWriter extends FilterWriter {
    LowerCaseWriter(Writer out) {
      super(out);
    }

    @Override
    public void write(int c) throws IOException {
      out.write(Character.toLowerCase(c));
    }

    @Override
    public void write(char[] buffer, int offset, int length) throws IOException {
      out.write(new String(buffer, offset, length).toLowerCase(Locale.ROOT));
    }

    @Override
    public void write(String text, int offset, int length) throws IOException {
      out.write(text.substring(offset, offset + length).toLowerCase(Locale.ROOT));
    }
  }
}
