package org.pddls.core.conformance;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;
import org.pddls.core.testing.CorpusManifest;
import org.pddls.core.write.PddlWriter;
import org.pddls.core.write.WriterSettings;

/**
 * A corpus pair parsed with our parser and written back with the canonical writer, as plain PDDL (the
 * external tools know nothing of {@code :context}; the corpus has none, so nothing is lost).
 */
record ExternalToolsRewrite(Path domain, Path problem) {

  private static final PddlParser PARSER = PddlParser.create();
  private static final PddlWriter WRITER = PddlWriter.create(WriterSettings.PLAIN_PDDL);

  /**
   * Writes {@code domain.pddl} and {@code problem.pddl} into {@code dir}. Bad input surfaces as the
   * parser's {@link org.pddls.core.diag.InputException}, whose message lists every diagnostic.
   */
  static ExternalToolsRewrite of(CorpusManifest.Pair pair, Path dir) throws IOException {
    Domain domain = PARSER.parseDomain(pair.domain(), ErrorHandler.silent());
    Problem problem = PARSER.parseProblem(pair.problem(), ErrorHandler.silent());
    Files.createDirectories(dir);
    return new ExternalToolsRewrite(write(domain, dir.resolve("domain.pddl")),
        write(problem, dir.resolve("problem.pddl")));
  }

  private static Path write(PddlDocument document, Path file) throws IOException {
    Files.writeString(file, WRITER.write(document), StandardCharsets.UTF_8);
    return file;
  }
}
