package org.pddls.cli;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import org.pddls.core.io.DocumentFormat;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.parser.ParserSettings;
import org.pddls.jena.rdf.JsonLdContextForm;
import org.pddls.jena.rdf.PddlRdf;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code pddls convert FILE --to FORMAT}: reads a document in one representation and writes it in another.
 * The formats are whatever {@link org.pddls.core.io.DocumentFormats} finds, so modules add formats without
 * this command knowing them.
 */
@Command(
    name = "convert",
    mixinStandardHelpOptions = true,
    description = {
      "Convert a domain or problem between representations.",
      "Formats: pddls (canonical PDDLS, with :context), pddl (plain PDDL: no :context, no :semantics),"
          + " and those other modules add (json, jsonld, turtle, ntriples when pddls-jena is present).",
      "The input format comes from the file extension, or --from.",
      "Writes to stdout, or with -o to OUT (completely or not at all).",
      "Exit status: 0 converted, 2 bad input or unknown format, 1 internal error."
    },
    footerHeading = "%nExample:%n",
    footer = {
      "  pddls convert domain.pddls --to pddl -o domain.pddl",
      "  pddls convert problem.txt --from pddls --to pddls"
    })
final class ConvertCommand extends CliCommand {

  @Parameters(index = "0", paramLabel = "FILE", description = "The document to convert.")
  Path file;

  @Option(names = "--to", required = true, paramLabel = "FORMAT", description = "Output format.")
  String to;

  @Option(names = "--from", paramLabel = "FORMAT", description = "Input format (default: by extension).")
  String from;

  @Option(names = {"-o", "--output"}, paramLabel = "OUT", description = "Output file (default: stdout).")
  Path output;

  @Mixin JsonLdContextOption contextOption = new JsonLdContextOption();

  @Override
  protected int run(Reporter reporter) {
    Formats formats = Formats.load();
    DocumentFormat target = formats.writable(to);
    JsonLdContextForm contextForm = contextOption.form(target.name().equals("jsonld"), reporter);
    if (contextForm == null) {
      return ExitCodes.BAD_INPUT;
    }
    DocumentFormat source = formats.forInput(file, from);
    PddlDocument document =
        new InputFiles(formats, ParserSettings.DEFAULT).read(file, source, reporter);
    DocumentWriter writer = contextForm == JsonLdContextForm.REFERENCE
        ? out -> PddlRdf.create().writeJsonLd(document, contextForm, out)
        : out -> target.write(document, out);
    if (output == null) {
      // Rendered in full before printing, so that a failure leaves no partial document on stdout.
      ByteArrayOutputStream buffer = new ByteArrayOutputStream();
      writer.write(buffer);
      out().print(buffer.toString(StandardCharsets.UTF_8));
      return ExitCodes.OK;
    }
    try {
      AtomicOutput.write(output, writer::write);
    } catch (IOException | UncheckedIOException e) {
      IOException cause = e instanceof UncheckedIOException u ? u.getCause() : (IOException) e;
      reporter.error(output.toString(), "cannot-write", "cannot write: " + describe(cause), "check the path");
      return ExitCodes.BAD_INPUT;
    }
    return ExitCodes.OK;
  }

  /** Writes the converted document. */
  private interface DocumentWriter {
    void write(OutputStream out);
  }

  private static String describe(IOException e) {
    if (e instanceof NoSuchFileException) {
      return "no such folder: " + e.getMessage();
    }
    if (e instanceof AccessDeniedException) {
      return "permission denied: " + e.getMessage();
    }
    String message = e.getMessage();
    return e.getClass().getSimpleName() + (message == null ? "" : " " + message);
  }
}
