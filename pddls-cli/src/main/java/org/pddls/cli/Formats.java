package org.pddls.cli;

import java.nio.file.Path;
import java.util.List;
import java.util.function.Predicate;
import java.util.stream.Collectors;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.core.io.DocumentFormat;
import org.pddls.core.io.DocumentFormats;
import org.pddls.core.model.SourceSpan;

/**
 * The document formats found on the class path (core, Jena, ...), looked up the way users name them, with
 * an error that lists the alternatives when a name or a file extension is unknown.
 */
final class Formats {

  private final DocumentFormats formats;

  private Formats(DocumentFormats formats) {
    this.formats = formats;
  }

  static Formats load() {
    return new Formats(DocumentFormats.load(Formats.class.getClassLoader()));
  }

  DocumentFormat writable(String name) {
    return formats.byName(name)
        .filter(DocumentFormat::canWrite)
        .orElseThrow(() -> unknown("output format '" + name + "'", DocumentFormat::canWrite));
  }

  DocumentFormat readable(String name) {
    return formats.byName(name)
        .filter(DocumentFormat::canRead)
        .orElseThrow(() -> unknown("input format '" + name + "'", DocumentFormat::canRead));
  }

  /** The format given by {@code --from}, else the one the file name's extension selects. */
  DocumentFormat forInput(Path file, String fromOption) {
    if (fromOption != null) {
      return readable(fromOption);
    }
    return formats.forFile(file)
        .orElseThrow(
            () ->
                new InputException(
                    Diagnostic.error(
                        new SourceSpan(file.toString(), 0, 0, 0, 0),
                        "unknown-extension",
                        "cannot tell the format from the file name",
                        "name it with --from; readable formats: " + describe(DocumentFormat::canRead))));
  }

  /** The format the extension selects, or null: for commands that read PDDL text by default. */
  DocumentFormat forFileOrNull(Path file) {
    return formats.forFile(file).orElse(null);
  }

  List<DocumentFormat> all() {
    return formats.all();
  }

  private InputException unknown(String what, Predicate<DocumentFormat> usable) {
    return new InputException(
        Diagnostic.error(
            Reporter.TOOL, "unknown-format", "unknown " + what, "available: " + describe(usable)));
  }

  /** e.g. {@code pddl (.pddl), pddls (.pddls), jsonld (.jsonld)}, sorted by name. */
  private String describe(Predicate<DocumentFormat> usable) {
    return formats.all().stream()
        .filter(usable)
        .sorted((a, b) -> a.name().compareTo(b.name()))
        .map(f -> f.name() + (f.fileExtensions().isEmpty() ? "" : " (" + String.join(" ", f.fileExtensions()) + ")"))
        .collect(Collectors.joining(", "));
  }
}
