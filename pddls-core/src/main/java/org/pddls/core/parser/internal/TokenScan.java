package org.pddls.core.parser.internal;

import java.util.List;
import org.antlr.v4.runtime.Token;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.parser.antlr.PddlsLexer;

/**
 * A linear pass over all tokens before the (recursive) parser runs. It reports lexical errors, refuses
 * nesting deeper than the limit (so that the parser never overflows its stack), and explains unbalanced
 * parentheses far better than a parser can: a section keyword such as {@code (:action} can only appear
 * directly inside {@code (define}, and an action part such as {@code :effect} only directly inside its
 * action, so meeting one deeper tells which parenthesis was left open.
 */
final class TokenScan {

  /** What the scan found. */
  enum Outcome {
    /** Nothing, or lexical errors only: the parser can run on the remaining tokens. */
    PARSEABLE,
    /** Too deep or unbalanced: the parser would only add noise. */
    STRUCTURAL_ERRORS
  }

  private final Spans spans;
  private final ErrorHandler errors;
  private final int maxDepth;

  /** Token indexes of the currently open '(' tokens, innermost last. */
  private int[] open = new int[64];
  private int depth;
  private List<Token> tokens;
  private boolean structural;
  /** The ')' that last closed a section, for "one ')' too many" messages. */
  private Token lastSectionClose;
  private Token lastSectionOpen;
  private boolean reportedStray;
  private Token topClose;

  TokenScan(Spans spans, ErrorHandler errors, int maxDepth) {
    this.spans = spans;
    this.errors = errors;
    this.maxDepth = maxDepth;
  }

  Outcome scan(List<Token> allTokens) {
    this.tokens = allTokens;
    int n = allTokens.size();
    for (int i = 0; i < n; i++) {
      Token t = allTokens.get(i);
      if (t.getChannel() == PddlsLexer.ERRORS) {
        i = lexicalError(i);
        continue;
      }
      switch (t.getType()) {
        case PddlsLexer.LP -> {
          if (!openParen(i)) {
            return Outcome.STRUCTURAL_ERRORS;
          }
        }
        case PddlsLexer.RP -> closeParen(t);
        case Token.EOF -> endOfInput(t);
        default -> inside(i, t);
      }
    }
    return structural ? Outcome.STRUCTURAL_ERRORS : Outcome.PARSEABLE;
  }

  private boolean openParen(int index) {
    Token t = tokens.get(index);
    Token next = nextOnDefaultChannel(index);
    if (next != null && isSectionKeyword(next.getType()) && depth != 1 && depth > 0) {
      missingCloseBefore(t, 1, "'" + next.getText() + "' starts a section");
    }
    if (depth == 0 && topClose != null && !reportedStray) {
      structural = true;
      reportedStray = true;
      errors.report(
          Diagnostic.error(
              spans.of(t),
              "unbalanced",
              "unexpected '(' after the end of the '(define' closed at " + position(topClose),
              "a PDDL file holds one (define ...); a ')' before this one may be one too many"));
    }
    if (depth >= maxDepth) {
      errors.report(
          Diagnostic.error(
              spans.of(t),
              "too-deep",
              "nesting deeper than " + maxDepth + " at " + t.getLine() + ":" + Spans.column(t),
              "simplify the formula: nest it at most " + maxDepth + " levels deep"));
      return false;
    }
    if (depth == open.length) {
      open = java.util.Arrays.copyOf(open, depth * 2);
    }
    open[depth++] = index;
    if (depth > 1 && topClose == null) {
      reportedStray = false;
    }
    return true;
  }

  private void closeParen(Token t) {
    if (depth == 0) {
      structural = true;
      if (reportedStray) {
        return; // one error for a run of text after the end
      }
      reportedStray = true;
      errors.report(
          Diagnostic.error(
              spans.of(t), "unbalanced", "unexpected ')': there is no '(' left to close", "remove it"));
      return;
    }
    depth--;
    if (depth == 0) {
      topClose = t;
    } else if (depth == 1) {
      lastSectionOpen = tokens.get(open[1]);
      lastSectionClose = t;
    }
  }

  private void endOfInput(Token eof) {
    if (depth == 0) {
      return;
    }
    structural = true;
    Token innermost = tokens.get(open[depth - 1]);
    String count = depth == 1 ? "a ')'" : depth + " ')'";
    String hint =
        depth == 1
            ? "add ')' at the end, or look for a ')' missing earlier"
            : "add the missing ')'; the innermost open one is " + describeOpen(open[depth - 1]);
    errors.report(
        Diagnostic.error(
            spans.of(eof.getLine() > 0 ? eof : innermost),
            "unbalanced",
            "missing " + count + " at end of input to close " + describeOpen(open[depth - 1]) + " opened at "
                + position(innermost),
            hint));
  }

  /** A token other than a parenthesis. */
  private void inside(int index, Token t) {
    int type = t.getType();
    if (depth == 0) {
      if (!reportedStray) {
        structural = true;
        reportedStray = true;
        errors.report(
            Diagnostic.error(
                spans.of(t),
                "unbalanced",
                topClose == null
                    ? "unexpected " + TokenText.quote(t) + " before '(define'"
                    : "unexpected " + TokenText.quote(t) + " after the end of the '(define' closed at " + position(topClose),
                topClose == null ? "a PDDL file is one (define ...)" : "a ')' before it may be one too many"));
      }
      return;
    }
    if (isActionPart(type) && depth > 2 && isActionOpen(open[1])) {
      missingCloseBefore(t, 2, "'" + t.getText() + "' is a part of the action");
    } else if (depth == 1 && type != PddlsLexer.DEFINE && !reportedStray && lastSectionClose != null) {
      structural = true;
      reportedStray = true;
      errors.report(
          Diagnostic.error(
              spans.of(t),
              "unbalanced",
              "unexpected " + TokenText.quote(t) + " directly inside '(define'",
              "the ')' at " + position(lastSectionClose) + " may be one too many: it closes "
                  + describeOpen(lastSectionOpen.getTokenIndex()) + " opened at " + position(lastSectionOpen)));
    }
  }

  /** Reports the '(' that should have been closed before {@code where} and repairs the stack to {@code keep}. */
  private void missingCloseBefore(Token where, int keep, String why) {
    structural = true;
    Token unclosed = tokens.get(open[keep]);
    Token innermost = tokens.get(open[depth - 1]);
    String detail =
        depth - 1 > keep
            ? " (the innermost one still open is " + describeOpen(open[depth - 1]) + " opened at " + position(innermost) + ")"
            : "";
    errors.report(
        Diagnostic.error(
            spans.of(where),
            "unbalanced",
            "missing ')' to close " + describeOpen(open[keep]) + " opened at " + position(unclosed) + detail,
            why + ": add the missing ')' before it"));
    depth = keep;
  }

  /** One diagnostic for a run of adjacent lexical-error tokens; returns the index of the run's last token. */
  private int lexicalError(int index) {
    Token t = tokens.get(index);
    switch (t.getType()) {
      case PddlsLexer.UNTERMINATED_ANGLE_IRI ->
          errors.report(
              Diagnostic.error(
                  spans.of(t),
                  "unterminated-iri",
                  "unterminated IRI " + TokenText.quote(t) + ": no '>' before the end of the line",
                  "close it with '>'; an IRI in <...> cannot contain spaces"));
      case PddlsLexer.UNTERMINATED_QUOTED ->
          errors.report(
              Diagnostic.error(
                  spans.of(t),
                  "unterminated-string",
                  "unterminated string " + TokenText.quote(t) + ": no closing '\"' on this line",
                  "close it with '\"'"));
      default -> {
        int last = index;
        while (last + 1 < tokens.size()) {
          Token next = tokens.get(last + 1);
          if (next.getType() != PddlsLexer.ERROR_CHAR || next.getStartIndex() != tokens.get(last).getStopIndex() + 1
              || next.getLine() != t.getLine()) {
            break;
          }
          last++;
        }
        Token end = tokens.get(last);
        String text = t.getInputStream().getText(org.antlr.v4.runtime.misc.Interval.of(t.getStartIndex(), end.getStopIndex()));
        errors.report(
            Diagnostic.error(
                spans.between(t, end),
                "unexpected-character",
                (last == index ? "unexpected character " : "unexpected characters ") + TokenText.quote(text),
                "PDDL names are letters, digits, '_', '-' and '.'; comments start with ';'"));
        return last;
      }
    }
    return index;
  }

  private Token nextOnDefaultChannel(int index) {
    for (int i = index + 1; i < tokens.size(); i++) {
      Token t = tokens.get(i);
      if (t.getChannel() == Token.DEFAULT_CHANNEL) {
        return t;
      }
    }
    return null;
  }

  /** {@code '(:action'}, {@code '(and'}, ...: the '(' with the token after it. */
  private String describeOpen(int index) {
    Token next = nextOnDefaultChannel(index);
    if (next == null || next.getType() == Token.EOF || next.getType() == PddlsLexer.LP) {
      return "'('";
    }
    String text = next.getText();
    return "'(" + (text.length() > 30 ? text.substring(0, 30) + "..." : text) + "'";
  }

  private boolean isActionOpen(int index) {
    Token next = nextOnDefaultChannel(index);
    return next != null
        && (next.getType() == PddlsLexer.K_ACTION || next.getType() == PddlsLexer.K_DURATIVE_ACTION);
  }

  private static String position(Token t) {
    return t.getLine() + ":" + Spans.column(t);
  }

  static boolean isSectionKeyword(int type) {
    return switch (type) {
      case PddlsLexer.K_DOMAIN, PddlsLexer.K_REQUIREMENTS, PddlsLexer.K_TYPES, PddlsLexer.K_CONSTANTS,
          PddlsLexer.K_PREDICATES, PddlsLexer.K_FUNCTIONS, PddlsLexer.K_CONSTRAINTS, PddlsLexer.K_ACTION,
          PddlsLexer.K_DURATIVE_ACTION, PddlsLexer.K_DERIVED, PddlsLexer.K_OBJECTS, PddlsLexer.K_INIT,
          PddlsLexer.K_GOAL, PddlsLexer.K_METRIC, PddlsLexer.K_LENGTH, PddlsLexer.K_CONTEXT -> true;
      default -> false;
    };
  }

  private static boolean isActionPart(int type) {
    return switch (type) {
      case PddlsLexer.K_PARAMETERS, PddlsLexer.K_PRECONDITION, PddlsLexer.K_EFFECT, PddlsLexer.K_DURATION,
          PddlsLexer.K_CONDITION -> true;
      default -> false;
    };
  }
}
