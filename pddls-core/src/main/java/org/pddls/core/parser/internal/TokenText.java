package org.pddls.core.parser.internal;

import org.antlr.v4.runtime.Token;

/** How a token found in the input is quoted in a message: short, printable, never the whole file. */
final class TokenText {

  private static final int MAX = 40;

  private TokenText() {}

  static String quote(Token token) {
    if (token.getType() == Token.EOF) {
      return "end of input";
    }
    return quote(token.getText());
  }

  static String quote(String text) {
    StringBuilder sb = new StringBuilder(Math.min(text.length(), MAX) + 8).append('\'');
    int shown = 0;
    for (int i = 0; i < text.length() && shown < MAX; ) {
      int cp = text.codePointAt(i);
      i += Character.charCount(cp);
      shown++;
      if (cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp < 0xA0) || cp == 0xFFFD || Character.getType(cp) == Character.FORMAT) {
        sb.append(String.format("\\u%04X", cp));
      } else {
        sb.appendCodePoint(cp);
      }
    }
    if (text.codePointCount(0, text.length()) > MAX) {
      sb.append("...");
    }
    return sb.append('\'').toString();
  }
}
