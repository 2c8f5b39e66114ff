package org.pddls.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.SourceSpan;
import org.pddls.jena.context.ContextResolver;
import org.pddls.jena.context.ContextSettings;
import picocli.CommandLine.Option;

/**
 * Where {@code :context} references may be loaded from: nothing but a local catalog unless the user says
 * so. Shared by every command that gives PDDLS names their IRIs.
 */
final class ContextOptions {

  @Option(
      names = "--catalog",
      paramLabel = "FILE",
      description = "catalog-v001.xml mapping context IRIs to local files.")
  Path catalog;

  @Option(
      names = "--allow-remote",
      paramLabel = "IRI-PREFIX",
      description = "Allow fetching contexts under this https IRI prefix (repeatable; default: none).")
  List<String> allowRemote = new ArrayList<>();

  @Option(
      names = "--allow-folder",
      paramLabel = "DIR",
      description = "Allow loading context files under this folder (repeatable; default: none).")
  List<Path> allowFolders = new ArrayList<>();

  /** The largest context document read: the command's {@code --max-input-size}. */
  long maxDocumentBytes = ContextSettings.DEFAULT.maxDocumentBytes();

  ContextSettings settings() {
    for (String prefix : allowRemote) {
      ContextSettings.remotePrefixProblem(prefix).ifPresent(problem -> {
        throw new InputException(Diagnostic.error(new SourceSpan("--allow-remote", 0, 0, 0, 0), "bad-remote-prefix",
            "'" + Messages.abbreviate(prefix) + "': " + problem, "give an https IRI prefix, e.g. https://example.org/contexts/"));
      });
    }
    ContextSettings.Builder b = ContextSettings.builder().maxDocumentBytes(maxDocumentBytes);
    if (catalog != null) {
      b.catalog(catalog);
    }
    allowRemote.forEach(b::allowRemote);
    allowFolders.forEach(b::allowFolder);
    return b.build();
  }

  ContextResolver resolver() {
    return ContextResolver.create(settings());
  }
}
