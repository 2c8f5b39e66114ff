package org.pddls.cli;

import java.util.Locale;
import org.pddls.jena.rdf.JsonLdContextForm;
import picocli.CommandLine.Option;

/** {@code --context embedded|reference}: how JSON-LD output gives its {@code @context}. */
final class JsonLdContextOption {

  @Option(names = "--context", paramLabel = "FORM",
      description = "With JSON-LD output: embedded (default; the whole context in the document, read alike by"
          + " every JSON-LD processor) or reference (the context by its IRI uri:pddls/..., for readers that"
          + " serve it).")
  String context;

  /** The form, or null after reporting a bad value or a use without JSON-LD output (exit 2). */
  JsonLdContextForm form(boolean jsonLdOutput, Reporter reporter) {
    if (context == null) {
      return JsonLdContextForm.EMBEDDED;
    }
    JsonLdContextForm form;
    try {
      form = JsonLdContextForm.valueOf(context.toUpperCase(Locale.ROOT));
    } catch (IllegalArgumentException e) {
      reporter.error("--context", "bad-option", "unknown context form '" + context + "'",
          "use embedded or reference");
      return null;
    }
    if (!jsonLdOutput) {
      reporter.error("--context", "bad-option", "--context applies to JSON-LD output only",
          "add --to jsonld (convert) or --format jsonld (plan), or leave --context out");
      return null;
    }
    return form;
  }
}
