package org.pddls.core.parser.internal;

import java.util.List;
import java.util.function.Function;
import org.antlr.v4.runtime.BailErrorStrategy;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.TokenSource;
import org.antlr.v4.runtime.atn.PredictionMode;
import org.antlr.v4.runtime.misc.ParseCancellationException;
import org.pddls.core.parser.antlr.PddlsGrammar;

/**
 * One parser instance, reused for every chunk (a section, an init element) of a streaming parse: SLL first,
 * full LL only when SLL gives up, no error reporting. A chunk that does not parse, or leaves tokens over,
 * ends the streaming parse ({@link StreamingParse.GiveUp}); the classic parse then reports the errors.
 */
final class ChunkParser {

  private final PddlsGrammar parser = new PddlsGrammar(null);
  private final TokenSource source;

  ChunkParser(TokenSource source) {
    this.source = source;
    parser.removeErrorListeners();
    parser.setErrorHandler(new BailErrorStrategy());
  }

  <T extends ParserRuleContext> T parse(List<Token> tokens, Function<PddlsGrammar, T> rule) {
    TokenListStream stream = new TokenListStream(tokens, source);
    try {
      return attempt(stream, rule, PredictionMode.SLL);
    } catch (ParseCancellationException e) {
      stream.seek(0);
      try {
        return attempt(stream, rule, PredictionMode.LL);
      } catch (ParseCancellationException again) {
        throw StreamingParse.GiveUp.INSTANCE;
      }
    }
  }

  private <T extends ParserRuleContext> T attempt(
      TokenListStream stream, Function<PddlsGrammar, T> rule, PredictionMode mode) {
    parser.setTokenStream(stream);
    parser.getInterpreter().setPredictionMode(mode);
    T ctx = rule.apply(parser);
    if (stream.LA(1) != Token.EOF) {
      throw StreamingParse.GiveUp.INSTANCE;
    }
    return ctx;
  }
}
