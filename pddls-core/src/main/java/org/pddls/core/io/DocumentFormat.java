package org.pddls.core.io;

import java.io.OutputStream;
import java.nio.file.Path;
import java.util.List;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.PddlDocument;

/**
 * SPI: one representation of a PDDLS document (PDDLS text, plain PDDL, PDDL-JSON, PDDL-JSON-LD, Turtle,
 * N-Triples, ...). Implementations register through {@code META-INF/services/org.pddls.core.io.DocumentFormat}
 * so that modules other than the core (pddls-jena) add formats without the core knowing them; find them
 * with {@link DocumentFormats}.
 */
public interface DocumentFormat {

  /** The name users type after {@code --to} / {@code --from}, lower case, e.g. {@code jsonld}. */
  String name();

  /** File name endings that select this format for reading, with the dot, e.g. {@code .jsonld}. */
  List<String> fileExtensions();

  /** Most formats read and write; a write-only or read-only one says so. */
  default boolean canRead() {
    return true;
  }

  default boolean canWrite() {
    return true;
  }

  /**
   * Reads one document. Diagnostics go to the handler; bad input ends in an
   * {@link org.pddls.core.diag.InputException}.
   */
  PddlDocument read(Path file, ErrorHandler handler);

  /** Writes one document, completely or not at all (callers write to a temporary file and move it). */
  void write(PddlDocument document, OutputStream out);
}
