package org.pddls.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.pddls.core.diag.Deadline;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.SourceSpan;
import org.pddls.jena.context.ContextResolver;
import org.pddls.jena.context.ContextSettings;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeSettings;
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

  /**
   * The knowledge in {@code files}, read by {@code deadline} with this command's catalog (which maps
   * {@code owl:imports} as it maps context references); empty when there are none.
   */
  KnowledgeBase knowledge(List<Path> files, Deadline deadline, ErrorHandler handler) {
    if (files.isEmpty()) {
      return KnowledgeBase.empty();
    }
    KnowledgeSettings.Builder settings = KnowledgeSettings.builder();
    if (catalog != null) {
      settings.catalog(catalog);
    }
    return KnowledgeBase.builder().settings(settings.build()).deadline(deadline).addAll(files).build(handler);
  }
}
