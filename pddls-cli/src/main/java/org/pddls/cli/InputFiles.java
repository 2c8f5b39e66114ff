package org.pddls.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.io.DocumentFormat;
import org.pddls.core.io.DocumentKinds;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.parser.ParserSettings;
import org.pddls.core.parser.PddlParser;

/**
 * Reads the documents named on the command line. PDDL text (the {@code pddl} and {@code pddls} formats, and
 * files whose extension names no format) goes through the parser with the command's settings, so that
 * {@code --strict} applies; other formats (JSON, RDF, ...) are read by their {@link DocumentFormat}.
 */
final class InputFiles {

  private final Formats formats;
  private final PddlParser parser;

  InputFiles(Formats formats, ParserSettings settings) {
    this.formats = formats;
    this.parser = PddlParser.create(settings);
  }

  /** Reads one file with the format its name selects; bad input ends in an {@link InputException}. */
  PddlDocument read(Path file, ErrorHandler handler) {
    return read(file, formats.forFileOrNull(file), handler);
  }

  /** Reads one file that must hold {@code kind}; the other kind is an error {@code wrong-kind} with {@code hint}. */
  <T extends PddlDocument> T read(Path file, Class<T> kind, String hint, ErrorHandler handler) {
    return DocumentKinds.expect(kind, read(file, handler), hint);
  }

  PddlDocument read(Path file, DocumentFormat format, ErrorHandler handler) {
    requireReadable(file);
    if (format == null || isPddlText(format)) {
      return parser.parse(file, handler);
    }
    return format.read(file, handler);
  }

  private static boolean isPddlText(DocumentFormat format) {
    return format.name().equals("pddl") || format.name().equals("pddls");
  }

  /** A missing file is the most common mistake: say it plainly instead of as an I/O failure. */
  static void requireReadable(Path file) {
    String problem = null;
    if (!Files.exists(file)) {
      problem = "no such file";
    } else if (Files.isDirectory(file)) {
      problem = "is a directory, not a file";
    } else if (!Files.isReadable(file)) {
      problem = "cannot be read (permission denied)";
    }
    if (problem != null) {
      throw new InputException(
          Diagnostic.error(
              new SourceSpan(file.toString(), 0, 0, 0, 0), "cannot-read", problem, "check the path"));
    }
  }
}
