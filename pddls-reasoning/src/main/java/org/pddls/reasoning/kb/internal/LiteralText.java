package org.pddls.reasoning.kb.internal;

import java.nio.charset.StandardCharsets;
import org.apache.jena.graph.Node;

/**
 * Follows a position in a literal's text back to the document that writes the literal: from the token's
 * opening quote (one, or three for a long string) through the document's characters, as long as each is the
 * literal's own character (an escape such as {@code \n} ends the walk: the two no longer match one to one).
 * Lines and columns as RIOT and a SPARQL parser give them: from 1, lines ending at LF.
 */
final class LiteralText {

  private LiteralText() {}

  /**
   * @return {line, column} in the document of position ({@code line}, {@code column}) of the literal's text,
   *     or null when the walk cannot reach it
   */
  static int[] follow(byte[] content, int tokenLine, int tokenColumn, Node literal, int line, int column) {
    if (!literal.isLiteral() || tokenLine < 1 || tokenColumn < 1 || line < 1 || column < 1) {
      return null;
    }
    String text = literal.getLiteralLexicalForm();
    int target = offsetOf(text, line, column);
    String doc = new String(content, StandardCharsets.UTF_8);
    int start = offsetOf(doc, tokenLine, tokenColumn);
    if (target < 0 || start < 0 || start >= doc.length()) {
      return null;
    }
    char quote = doc.charAt(start);
    if (quote != '"' && quote != '\'') {
      return null;
    }
    int at = start + (doc.startsWith(String.valueOf(quote).repeat(3), start) ? 3 : 1);
    for (int i = 0; i < target; i++, at++) {
      if (at >= doc.length() || doc.charAt(at) != text.charAt(i) || text.charAt(i) == '\\') {
        return null;
      }
    }
    return NestingDepth.lineAndColumn(doc, at);
  }

  /** The offset of a line and column (from 1, lines ending at LF), or -1 beyond the text. */
  private static int offsetOf(String s, int line, int column) {
    int offset = LineEndPositions.lineStart(s, line);
    if (offset < 0) {
      return -1;
    }
    int end = s.indexOf('\n', offset);
    int lineEnd = end < 0 ? s.length() : end;
    int at = offset + column - 1;
    return at <= lineEnd ? at : -1;
  }
}
