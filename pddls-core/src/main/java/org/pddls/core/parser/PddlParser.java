package org.pddls.core.parser;

import java.nio.file.Path;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.SyntaxException;
import org.pddls.core.io.DocumentKinds;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.internal.ParserEngine;

/**
 * Parses PDDL 3.1 and PDDLS text into the immutable model. Thread-safe and reusable. Every syntax error of an
 * input is reported to the handler, then a {@link org.pddls.core.diag.SyntaxException} is thrown; nothing
 * else escapes (no ANTLR console output, no stack overflow on deep nesting).
 */
public final class PddlParser {

  private final ParserSettings settings;
  private final ParserEngine engine;

  private PddlParser(ParserSettings settings) {
    this.settings = java.util.Objects.requireNonNull(settings, "settings");
    this.engine = new ParserEngine(settings);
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
    return engine.parse(file, handler);
  }

  /** Parses text; {@code sourceName} appears in diagnostics. */
  public PddlDocument parse(String text, String sourceName, ErrorHandler handler) {
    return engine.parse(text, sourceName, handler);
  }

  /** Parses a file that must hold a domain; a problem is a {@link SyntaxException}. */
  public Domain parseDomain(Path file, ErrorHandler handler) {
    return expect(Domain.class, parse(file, handler), handler);
  }

  /** Parses a file that must hold a problem; a domain is a {@link SyntaxException}. */
  public Problem parseProblem(Path file, ErrorHandler handler) {
    return expect(Problem.class, parse(file, handler), handler);
  }

  /** Parses text that must hold a domain. */
  public Domain parseDomain(String text, String sourceName, ErrorHandler handler) {
    return expect(Domain.class, parse(text, sourceName, handler), handler);
  }

  /** Parses text that must hold a problem. */
  public Problem parseProblem(String text, String sourceName, ErrorHandler handler) {
    return expect(Problem.class, parse(text, sourceName, handler), handler);
  }

  private static <T extends PddlDocument> T expect(Class<T> kind, PddlDocument document, ErrorHandler handler) {
    try {
      return DocumentKinds.expect(kind, document, "pass the " + DocumentKinds.kindName(kind) + " file here");
    } catch (SyntaxException e) {
      if (handler != null) {
        e.errors().forEach(handler::report);
      }
      throw e;
    }
  }
}
