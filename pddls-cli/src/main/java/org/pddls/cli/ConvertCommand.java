package org.pddls.cli;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import org.pddls.core.diag.Deadline;
import org.pddls.core.io.DocumentFormat;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.ParserSettings;
import org.pddls.jena.context.ContextResolver;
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
      "Writes to stdout, or with -o to OUT (completely or not at all; a device or FIFO is written into).",
      "A :context is loaded as 'pddls check' loads it (--catalog, --allow-folder, --allow-remote).",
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

  @Mixin ContextOptions contextOptions = new ContextOptions();

  @Mixin JsonLdContextOption contextOption = new JsonLdContextOption();

  @Override
  protected int run(Reporter reporter) {
    if (output != null) {
      AtomicOutput.checkTarget(output);
    }
    Formats formats = Formats.load();
    DocumentFormat target = formats.writable(to);
    JsonLdContextForm contextForm = contextOption.form(target.name().equals("jsonld"), reporter);
    if (contextForm == null) {
      return ExitCodes.BAD_INPUT;
    }
    DocumentFormat source = formats.forInput(file, from);
    PddlDocument document =
        new InputFiles(formats, ParserSettings.DEFAULT).read(file, source, reporter);
    checkContext(document, reporter);
    AtomicOutput.Content content;
    if (contextForm == JsonLdContextForm.REFERENCE) {
      content = out -> PddlRdf.create().writeJsonLd(document, contextForm, out);
    } else if (document.context() != null && LinkedRdfOutput.handles(target.name())) {
      content = LinkedRdfOutput.of(document, target.name(), file, contextOptions.resolver());
    } else {
      content = out -> target.write(document, out);
    }
    if (output == null) {
      // Rendered in full before printing, so that a failure leaves no partial document on stdout.
      ByteArrayOutputStream buffer = new ByteArrayOutputStream();
      try {
        content.writeTo(buffer);
      } catch (IOException e) {
        throw new UncheckedIOException(e);
      }
      out().print(buffer.toString(StandardCharsets.UTF_8));
      return ExitCodes.OK;
    }
    AtomicOutput.write(output, content, Deadline.NONE, null,
        () -> err().println("pddls convert: waiting for a process to read the FIFO " + output + " (Ctrl-C stops)"));
    return ExitCodes.OK;
  }

  /**
   * The document's {@code :context} is loaded as {@code check} loads it, so that a reference that cannot be
   * loaded is reported at the reference, with the context's code, before any format needs its meaning.
   */
  private void checkContext(PddlDocument document, Reporter reporter) {
    if (document.context() == null) {
      return;
    }
    ContextResolver contexts = contextOptions.resolver();
    if (document instanceof Domain domain) {
      contexts.resolve(domain, reporter);
    } else if (document instanceof Problem problem) {
      contexts.resolve(problem, null, reporter);
    }
  }
}
