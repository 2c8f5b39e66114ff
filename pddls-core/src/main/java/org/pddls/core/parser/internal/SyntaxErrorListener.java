package org.pddls.core.parser.internal;

import org.antlr.v4.runtime.BaseErrorListener;
import org.antlr.v4.runtime.Parser;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.RecognitionException;
import org.antlr.v4.runtime.Recognizer;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.misc.IntervalSet;
import org.antlr.v4.runtime.tree.ParseTree;
import org.antlr.v4.runtime.tree.TerminalNode;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.parser.antlr.PddlsGrammar;
import org.pddls.core.parser.antlr.PddlsLexer;

/**
 * Replaces ANTLR's console listener: each syntax error becomes a Diagnostic in our words (what was found,
 * in which construct, what could come instead) rather than "extraneous input ... expecting {...}".
 */
final class SyntaxErrorListener extends BaseErrorListener {

  private final Spans spans;
  private final ErrorHandler errors;

  SyntaxErrorListener(Spans spans, ErrorHandler errors) {
    this.spans = spans;
    this.errors = errors;
  }

  @Override
  public void syntaxError(
      Recognizer<?, ?> recognizer,
      Object offendingSymbol,
      int line,
      int charPositionInLine,
      String msg,
      RecognitionException e) {
    if (!(recognizer instanceof Parser parser) || !(offendingSymbol instanceof Token found)) {
      // The lexer has a catch-all rule and never calls this; kept so that nothing reaches the console.
      errors.report(Diagnostic.error(spans.at(line, charPositionInLine + 1), "syntax", msg, ""));
      return;
    }
    IntervalSet expected = expected(parser, e);
    if (reported > 0 && found.getType() == PddlsLexer.RP && expected.size() == 1 && expected.contains(Token.EOF)) {
      return; // the tail of the recovery from an earlier error, not an error of its own
    }
    reported++;
    ParserRuleContext ctx = e != null && e.getCtx() instanceof ParserRuleContext c ? c : parser.getContext();
    String where = where(ctx);
    if (found.getType() == PddlsLexer.KEYWORD) {
      errors.report(
          Diagnostic.error(
              spans.of(found),
              "unknown-keyword",
              "unknown keyword " + TokenText.quote(found) + where,
              "known here: " + known(ctx, expected)));
      return;
    }
    String message = "unexpected " + TokenText.quote(found) + where + "; expected " + ExpectedTokens.describe(expected);
    Token before = previous(parser, found);
    String hint =
        before != null && before.getType() == PddlsLexer.MINUS && !expected.contains(PddlsLexer.IRI)
            ? "write a type after '-', such as '- object' or '- (either t1 t2)'"
            : hint(found, expected, ctx);
    errors.report(Diagnostic.error(spans.of(found), "syntax", message, hint));
  }

  private int reported;

  private static final String DOMAIN_SECTIONS =
      ":requirements, :types, :constants, :predicates, :functions, :constraints, :action, :durative-action, "
          + ":derived, :context";
  private static final String PROBLEM_SECTIONS =
      ":domain, :requirements, :objects, :init, :goal, :constraints, :metric, :length, :context";

  private static String known(ParserRuleContext ctx, IntervalSet expected) {
    for (ParserRuleContext c = ctx; c != null; c = c.getParent()) {
      if (c instanceof PddlsGrammar.ActionDefContext) {
        return ":parameters, :precondition, :effect";
      }
      if (c instanceof PddlsGrammar.DurativeActionDefContext) {
        return ":parameters, :duration, :condition, :effect";
      }
      if (c instanceof PddlsGrammar.DomainContext) {
        return DOMAIN_SECTIONS;
      }
      if (c instanceof PddlsGrammar.ProblemContext) {
        return PROBLEM_SECTIONS;
      }
    }
    return ExpectedTokens.describe(expected);
  }

  private static Token previous(Parser parser, Token found) {
    if (!(parser.getInputStream() instanceof org.antlr.v4.runtime.BufferedTokenStream tokens)) {
      return null;
    }
    for (int i = found.getTokenIndex() - 1; i >= 0; i--) {
      Token t = tokens.get(i);
      if (t.getChannel() == Token.DEFAULT_CHANNEL) {
        return t;
      }
    }
    return null;
  }

  private static IntervalSet expected(Parser parser, RecognitionException e) {
    try {
      IntervalSet set = e != null ? e.getExpectedTokens() : null;
      return set != null && !set.isNil() ? set : parser.getExpectedTokens();
    } catch (RuntimeException ignored) {
      return new IntervalSet();
    }
  }

  private static String hint(Token found, IntervalSet expected, ParserRuleContext ctx) {
    Token open = innermostOpen(ctx);
    if (found.getType() == Token.EOF) {
      return "the input ends too early";
    }
    if (expected.contains(PddlsLexer.RP) && expected.size() == 1 && open != null) {
      return "close " + describe(open, ctx) + " opened at " + open.getLine() + ":" + Spans.column(open)
          + " with ')' before " + TokenText.quote(found);
    }
    if (expected.contains(PddlsLexer.MINUS) && found.getType() == PddlsLexer.IRI) {
      return "a term mapping is 'term - IRI'";
    }
    if (found.getType() == PddlsLexer.RP && open != null) {
      return "complete " + describe(open, ctx) + " opened at " + open.getLine() + ":" + Spans.column(open);
    }
    return "replace or remove " + TokenText.quote(found);
  }

  private static Token innermostOpen(ParserRuleContext ctx) {
    for (ParserRuleContext c = ctx; c != null; c = c.getParent()) {
      Token start = c.getStart();
      if (start != null && start.getType() == PddlsLexer.LP) {
        return start;
      }
    }
    return null;
  }

  private static String describe(Token open, ParserRuleContext ctx) {
    for (ParserRuleContext c = ctx; c != null; c = c.getParent()) {
      if (c.getStart() == open && c.getChildCount() > 1 && c.getChild(1) instanceof TerminalNode t) {
        return "'(" + t.getText() + "'";
      }
      if (c.getStart() == open && c.getChildCount() > 1 && c.getChild(1) instanceof ParserRuleContext p) {
        return "'(" + TokenText.quote(p.getStart()).replace("'", "") + "'";
      }
    }
    return "'('";
  }

  /** " in (:action move", " in the :init section", or "". */
  static String where(ParserRuleContext ctx) {
    for (ParserRuleContext c = ctx; c != null; c = c.getParent()) {
      if (c.getChildCount() < 2 || !(c.getChild(1) instanceof TerminalNode keyword)) {
        continue;
      }
      int type = keyword.getSymbol().getType();
      if (type == PddlsLexer.K_ACTION || type == PddlsLexer.K_DURATIVE_ACTION) {
        String name = c.getChildCount() > 2 && c.getChild(2) instanceof PddlsGrammar.NameContext n ? " " + n.getText() : "";
        return " in (" + keyword.getText() + name;
      }
      if (TokenScan.isSectionKeyword(type)) {
        return " in the " + keyword.getText() + " section";
      }
      if (type == PddlsLexer.DEFINE) {
        ParseTree kind = c.getChildCount() > 3 ? c.getChild(3) : null;
        return kind == null ? "" : " in the " + kind.getText().toLowerCase(java.util.Locale.ROOT);
      }
    }
    return "";
  }
}
