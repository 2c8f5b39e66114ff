package org.pddls.core.parser.internal;

import java.util.List;
import org.antlr.v4.runtime.CommonToken;
import org.antlr.v4.runtime.RuleContext;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.TokenSource;
import org.antlr.v4.runtime.TokenStream;
import org.antlr.v4.runtime.WritableToken;
import org.antlr.v4.runtime.misc.Interval;

/**
 * The tokens of one chunk, already read, as the parser's input: a plain list and an EOF after it. Cheaper
 * than a {@code CommonTokenStream} over a {@code ListTokenSource}, which a streaming parse would otherwise
 * set up once per section and per non-plain init element. Token indexes are renumbered from 0 within the
 * chunk; {@link Spans#of(org.antlr.v4.runtime.ParserRuleContext)} only compares indexes of one chunk.
 */
final class TokenListStream implements TokenStream {

  private final List<Token> tokens;
  private final TokenSource source;
  private final Token eof;
  private int p;

  TokenListStream(List<Token> tokens, TokenSource source) {
    this.tokens = tokens;
    this.source = source;
    for (int i = 0; i < tokens.size(); i++) {
      if (tokens.get(i) instanceof WritableToken w) {
        w.setTokenIndex(i);
      }
    }
    Token last = tokens.isEmpty() ? null : tokens.get(tokens.size() - 1);
    CommonToken end = new CommonToken(Token.EOF, "<EOF>");
    if (last != null) {
      end.setLine(last.getLine());
      end.setCharPositionInLine(last.getCharPositionInLine() + Math.max(1, last.getStopIndex() - last.getStartIndex() + 1));
      end.setStartIndex(last.getStopIndex() + 1);
      end.setStopIndex(last.getStopIndex());
    }
    end.setTokenIndex(tokens.size());
    this.eof = end;
  }

  @Override
  public Token LT(int k) {
    if (k == 0) {
      return null;
    }
    int i = k < 0 ? p + k : p + k - 1;
    return i < 0 ? null : get(i);
  }

  @Override
  public Token get(int index) {
    return index < tokens.size() ? tokens.get(index) : eof;
  }

  @Override
  public int LA(int i) {
    Token t = LT(i);
    return t == null ? 0 : t.getType();
  }

  @Override
  public void consume() {
    if (p >= tokens.size()) {
      throw new IllegalStateException("cannot consume EOF");
    }
    p++;
  }

  @Override
  public int mark() {
    return -1;
  }

  @Override
  public void release(int marker) {
    // nothing is discarded: the whole chunk is in memory
  }

  @Override
  public int index() {
    return p;
  }

  @Override
  public void seek(int index) {
    p = Math.max(0, Math.min(index, tokens.size()));
  }

  @Override
  public int size() {
    return tokens.size() + 1;
  }

  @Override
  public String getSourceName() {
    return source.getSourceName();
  }

  @Override
  public TokenSource getTokenSource() {
    return source;
  }

  @Override
  public String getText(Interval interval) {
    StringBuilder sb = new StringBuilder();
    for (int i = Math.max(0, interval.a); i <= interval.b && i < tokens.size(); i++) {
      sb.append(tokens.get(i).getText());
    }
    return sb.toString();
  }

  @Override
  public String getText() {
    return getText(Interval.of(0, tokens.size() - 1));
  }

  @Override
  public String getText(RuleContext ctx) {
    return getText(ctx.getSourceInterval());
  }

  @Override
  public String getText(Token start, Token stop) {
    return start == null || stop == null ? "" : getText(Interval.of(start.getTokenIndex(), stop.getTokenIndex()));
  }
}
