package org.pddls.core.parser.internal;

import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;
import org.pddls.core.model.SourceSpan;

/**
 * Source spans of tokens and parse-tree nodes: 1-based lines and columns (ANTLR's columns are 0-based),
 * the end at the last character of the construct.
 */
final class Spans {

  private final String file;

  Spans(String file) {
    this.file = file;
  }

  String file() {
    return file;
  }

  SourceSpan of(Token token) {
    return new SourceSpan(
        file, token.getLine(), column(token), token.getLine(), column(token) + length(token) - 1);
  }

  SourceSpan of(ParserRuleContext ctx) {
    Token start = ctx.getStart();
    Token stop = ctx.getStop();
    if (stop == null || stop.getTokenIndex() < start.getTokenIndex()) {
      // A rule that matched nothing (an empty typed list): point at where it would have been.
      return SourceSpan.at(file, start.getLine(), column(start));
    }
    return between(start, stop);
  }

  SourceSpan between(Token start, Token stop) {
    return new SourceSpan(
        file, start.getLine(), column(start), stop.getLine(), column(stop) + length(stop) - 1);
  }

  SourceSpan at(int line, int column) {
    return SourceSpan.at(file, line, column);
  }

  static int column(Token token) {
    return token.getCharPositionInLine() + 1;
  }

  private static int length(Token token) {
    if (token.getType() == Token.EOF) {
      return 1;
    }
    return Math.max(1, token.getStopIndex() - token.getStartIndex() + 1);
  }
}
