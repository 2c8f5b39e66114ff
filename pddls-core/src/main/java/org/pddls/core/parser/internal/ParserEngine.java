package org.pddls.core.parser.internal;

import java.io.IOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import org.antlr.v4.runtime.BailErrorStrategy;
import org.antlr.v4.runtime.CharStreams;
import org.antlr.v4.runtime.CodePointCharStream;
import org.antlr.v4.runtime.CommonTokenStream;
import org.antlr.v4.runtime.DefaultErrorStrategy;
import org.antlr.v4.runtime.atn.PredictionMode;
import org.antlr.v4.runtime.misc.ParseCancellationException;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.PddlsException;
import org.pddls.core.diag.SyntaxException;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.parser.ParserSettings;
import org.pddls.core.parser.antlr.PddlsGrammar;
import org.pddls.core.parser.antlr.PddlsLexer;

/**
 * One parse, start to end: read and decode, then the streaming parse ({@link StreamingParse}: linear, one
 * section at a time) and, only when that gives up on bad input, the classic one: lex, pre-scan, parse (fast
 * SLL first, full LL with error reporting only when that fails), build the model. Every problem becomes a diagnostic and, at the end of
 * the pass, a {@link SyntaxException}; nothing else leaves.
 */
public final class ParserEngine {

  private final ParserSettings settings;

  public ParserEngine(ParserSettings settings) {
    this.settings = settings;
  }

  public PddlDocument parse(Path file, ErrorHandler handler) {
    String name = file.toString();
    DiagnosticCollector collector = collector(handler);
    Spans spans = new Spans(name);
    byte[] bytes = read(file, spans, collector);
    if (bytes == null) {
      collector.throwIfErrors();
    }
    String text = SourceDecoder.decode(bytes, spans, collector);
    collector.throwIfErrors();
    return parse(text, spans, collector);
  }

  public PddlDocument parse(String text, String sourceName, ErrorHandler handler) {
    DiagnosticCollector collector = collector(handler);
    Spans spans = new Spans(sourceName == null ? "" : sourceName);
    if (text.length() > settings.maxInputBytes()) {
      collector.report(tooLarge(spans, text.length()));
    }
    collector.throwIfErrors();
    return parse(SourceDecoder.withoutBom(text), spans, collector);
  }

  private DiagnosticCollector collector(ErrorHandler handler) {
    return new DiagnosticCollector(handler, Math.max(1, settings.maxErrors()), SyntaxException::new);
  }

  private PddlDocument parse(String text, Spans spans, DiagnosticCollector collector) {
    try {
      return parseText(text, spans, collector);
    } catch (PddlsException e) {
      throw e;
    } catch (StackOverflowError e) {
      // The pre-scan bounds the nesting, so this takes a tiny thread stack or a huge maxNestingDepth.
      collector.report(
          Diagnostic.error(
              SourceSpan.at(spans.file(), 1, 1),
              "too-deep",
              "nesting too deep to parse (stack overflow)",
              "simplify the input: nest it less deeply"));
    } catch (RuntimeException e) {
      collector.report(
          Diagnostic.error(
              SourceSpan.at(spans.file(), 1, 1),
              "internal-error",
              "internal parser error: " + e,
              "please report this input to the PDDLS developers"));
    }
    collector.throwIfErrors();
    throw new IllegalStateException("unreachable");
  }

  private PddlDocument parseText(String written, Spans spans, DiagnosticCollector collector) {
    String text = LineEnds.loneCrAsLf(written);
    CodePointCharStream chars = CharStreams.fromString(text, spans.file());
    // Token indexes count code points; they are char indexes into text when it has no surrogate pairs.
    String source = chars.size() == text.length() ? text : null;
    StreamingParse streaming = new StreamingParse(chars, source, spans, settings);
    PddlDocument streamed = streaming.parse();
    if (streamed != null) {
      streaming.replayDiagnostics(collector);
      collector.throwIfErrors();
      return streamed;
    }
    return parseClassic(chars, source, spans, collector);
  }

  /**
   * The whole file at once: all tokens, the pre-scan, one parse tree. Only for input the streaming parse
   * gave up on (it has an error, or is pathological), so its job is the best diagnostics, not speed.
   */
  private PddlDocument parseClassic(
      CodePointCharStream chars, String source, Spans spans, DiagnosticCollector collector) {
    chars.seek(0);
    PddlsLexer lexer = new PddlsLexer(chars);
    lexer.removeErrorListeners();
    SyntaxErrorListener listener = new SyntaxErrorListener(spans, collector);
    lexer.addErrorListener(listener);
    CommonTokenStream tokens = new CommonTokenStream(lexer);
    tokens.fill();

    TokenScan.Outcome outcome =
        new TokenScan(spans, collector, settings.maxNestingDepth()).scan(tokens.getTokens());
    if (outcome == TokenScan.Outcome.STRUCTURAL_ERRORS) {
      collector.throwIfErrors();
    }

    PddlsGrammar.DocumentContext tree = parseTree(tokens, listener);
    collector.throwIfErrors();

    PddlDocument document = new DocumentBuilder(new Builders(spans, collector, settings, source)).document(tree);
    collector.throwIfErrors();
    return document;
  }

  /** The classic parse alone (package-private): tests hold the streaming parse to it. */
  PddlDocument parseClassic(String written, String sourceName, ErrorHandler handler) {
    String text = LineEnds.loneCrAsLf(written);
    DiagnosticCollector collector = collector(handler);
    Spans spans = new Spans(sourceName);
    CodePointCharStream chars = CharStreams.fromString(text, sourceName);
    return parseClassic(chars, chars.size() == text.length() ? text : null, spans, collector);
  }

  /** SLL with bail-out is right for nearly all input and much faster; LL gives the real error messages. */
  private static PddlsGrammar.DocumentContext parseTree(CommonTokenStream tokens, SyntaxErrorListener listener) {
    PddlsGrammar parser = new PddlsGrammar(tokens);
    parser.removeErrorListeners();
    parser.getInterpreter().setPredictionMode(PredictionMode.SLL);
    parser.setErrorHandler(new BailErrorStrategy());
    try {
      return parser.document();
    } catch (ParseCancellationException e) {
      tokens.seek(0);
      parser.reset();
      parser.addErrorListener(listener);
      parser.setErrorHandler(new DefaultErrorStrategy());
      parser.getInterpreter().setPredictionMode(PredictionMode.LL);
      return parser.document();
    }
  }

  private byte[] read(Path file, Spans spans, DiagnosticCollector collector) {
    SourceSpan where = SourceSpan.at(spans.file(), 0, 0);
    try {
      long size = Files.size(file);
      if (size > settings.maxInputBytes()) {
        collector.report(tooLarge(spans, size));
        return null;
      }
      return Files.readAllBytes(file);
    } catch (NoSuchFileException e) {
      collector.report(Diagnostic.error(where, "no-such-file", "no such file", "check the file name"));
    } catch (AccessDeniedException e) {
      collector.report(Diagnostic.error(where, "io-error", "permission denied", "check the file's permissions"));
    } catch (IOException | OutOfMemoryError e) {
      collector.report(
          Diagnostic.error(where, "io-error", "cannot read the file: " + e.getMessage(), "check the file"));
    }
    return null;
  }

  private Diagnostic tooLarge(Spans spans, long size) {
    return Diagnostic.error(
        SourceSpan.at(spans.file(), 0, 0),
        "too-large",
        "input too large: " + size + " bytes, the limit is " + settings.maxInputBytes(),
        "raise ParserSettings.maxInputBytes");
  }
}
