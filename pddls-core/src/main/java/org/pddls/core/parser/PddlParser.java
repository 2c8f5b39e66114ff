package org.pddls.core.parser;

import java.nio.file.Path;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.Problem;

/**
 * Parses PDDL 3.1 and PDDLS text into the immutable model. Thread-safe and reusable. Every syntax error of an
 * input is reported to the handler, then a {@link org.pddls.core.diag.SyntaxException} is thrown; nothing
 * else escapes (no ANTLR console output, no stack overflow on deep nesting).
 */
public final class PddlParser {

  private final ParserSettings settings;

  private PddlParser(ParserSettings settings) {
    this.settings = settings;
  }

  public static PddlParser create() {
    return new PddlParser(ParserSettings.DEFAULT);
  }

  public static PddlParser create(ParserSettings settings) {
    return new PddlParser(settings);
  }

  public ParserSettings settings() {
    return settings;
  }

  /** Reads a file (strict UTF-8) and parses it; the file name appears in every diagnostic. */
  public PddlDocument parse(Path file, ErrorHandler handler) {
    throw new UnsupportedOperationException("in progress");
  }

  /** Parses text; {@code sourceName} appears in diagnostics. */
  public PddlDocument parse(String text, String sourceName, ErrorHandler handler) {
    throw new UnsupportedOperationException("in progress");
  }

  public Domain parseDomain(Path file, ErrorHandler handler) {
    throw new UnsupportedOperationException("in progress");
  }

  public Problem parseProblem(Path file, ErrorHandler handler) {
    throw new UnsupportedOperationException("in progress");
  }
}
